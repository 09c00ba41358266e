name: "r2-stacks-fruit-pyramid"
batch: "reading-r2"
style: "stacks-piles"
description: "On the dining table there's a pyramid of fruit. The base is a square of nine ordinary oranges, three by three. On top of those sits a layer of four blood oranges, and a single lemon is balanced at the very top - my daughter's idea of a joke. A small knife lies to the right of the pyramid, and an empty fruit bowl sits behind it."
requests:
  - text: "the lemon"
    targets: ["lemon-1"]
  - text: "a blood orange"
    targets: ["or-m-00", "or-m-01", "or-m-10", "or-m-11"]
  - text: "an orange"
    targets: ["or-b-00", "or-b-01", "or-b-02", "or-b-10", "or-b-11", "or-b-12", "or-b-20", "or-b-21", "or-b-22", "or-m-00", "or-m-01", "or-m-10", "or-m-11"]
  - text: "the fruit bowl"
    targets: ["bowl-1"]
objects:
  - id: "or-b-00"
    category: "orange"
    position: [-0.08, 0.37, 0.04]
  - id: "or-b-01"
    category: "orange"
    position: [0.0, 0.37, 0.04]
  - id: "or-b-02"
    category: "orange"
    position: [0.08, 0.37, 0.04]
  - id: "or-b-10"
    category: "orange"
    position: [-0.08, 0.45, 0.04]
  - id: "or-b-11"
    category: "orange"
    position: [0.0, 0.45, 0.04]
  - id: "or-b-12"
    category: "orange"
    position: [0.08, 0.45, 0.04]
  - id: "or-b-20"
    category: "orange"
    position: [-0.08, 0.53, 0.04]
  - id: "or-b-21"
    category: "orange"
    position: [0.0, 0.53, 0.04]
  - id: "or-b-22"
    category: "orange"
    position: [0.08, 0.53, 0.04]
  - id: "or-m-00"
    category: "orange"
    position: [-0.04, 0.41, 0.0966]
    rests_on: ["or-b-00", "or-b-01", "or-b-10", "or-b-11"]
    kind: "blood orange"
  - id: "or-m-01"
    category: "orange"
    position: [0.04, 0.41, 0.0966]
    rests_on: ["or-b-01", "or-b-02", "or-b-11", "or-b-12"]
    kind: "blood orange"
  - id: "or-m-10"
    category: "orange"
    position: [-0.04, 0.49, 0.0966]
    rests_on: ["or-b-10", "or-b-11", "or-b-20", "or-b-21"]
    kind: "blood orange"
  - id: "or-m-11"
    category: "orange"
    position: [0.04, 0.49, 0.0966]
    rests_on: ["or-b-11", "or-b-12", "or-b-21", "or-b-22"]
    kind: "blood orange"
  - id: "lemon-1"
    category: "lemon"
    position: [0.0, 0.45, 0.1532]
    rests_on: ["or-m-00", "or-m-01", "or-m-10", "or-m-11"]
  - id: "knife-1"
    category: "knife"
    position: [0.25, 0.45, 0.01]
  - id: "bowl-1"
    category: "bowl"
    position: [0.0, 0.75, 0.05]
    state: "empty"
    kind: "fruit bowl"
