name: "r2-typos-dining-bowls"
batch: "reading-r2"
style: "typos"
description: "Dinning table: four placemats in a row along the front, each one with a bowl on it. The bowls are all blue exept the second from the left wich is white. A soup tureen in the midle at the back with a laddle in it, and a basket of bread either side of the tureen. Theres a jug of water in front of the tureen, and a pile of six folded napkins next to the right hand basket."
requests:
  - text: "the white bowl"
    targets: ["bowl-2"]
  - text: "a blue bowl"
    targets: ["bowl-1", "bowl-3", "bowl-4"]
  - text: "a napkin"
    targets: ["napkin-1", "napkin-2", "napkin-3", "napkin-4", "napkin-5", "napkin-6"]
  - text: "the ladle"
    targets: ["ladle-1"]
objects:
  - id: "mat-1"
    category: "placemat"
    position: [-0.45, 0.2, 0.002]
  - id: "bowl-1"
    category: "bowl"
    position: [-0.45, 0.2, 0.034]
    rests_on: "mat-1"
    color: "blue"
  - id: "mat-2"
    category: "placemat"
    position: [-0.15, 0.2, 0.002]
  - id: "bowl-2"
    category: "bowl"
    position: [-0.15, 0.2, 0.034]
    rests_on: "mat-2"
    color: "white"
  - id: "mat-3"
    category: "placemat"
    position: [0.15, 0.2, 0.002]
  - id: "bowl-3"
    category: "bowl"
    position: [0.15, 0.2, 0.034]
    rests_on: "mat-3"
    color: "blue"
  - id: "mat-4"
    category: "placemat"
    position: [0.45, 0.2, 0.002]
  - id: "bowl-4"
    category: "bowl"
    position: [0.45, 0.2, 0.034]
    rests_on: "mat-4"
    color: "blue"
  - id: "tureen-1"
    category: "tureen"
    position: [0.0, 0.65, 0.08]
  - id: "ladle-1"
    category: "ladle"
    position: [0.0, 0.65, 0.12]
    in: "tureen-1"
  - id: "basket-1"
    category: "basket"
    position: [-0.25, 0.65, 0.05]
    contents: "bread"
  - id: "basket-2"
    category: "basket"
    position: [0.25, 0.65, 0.05]
    contents: "bread"
  - id: "jug-1"
    category: "jug"
    position: [0.0, 0.45, 0.1]
    contents: "water"
  - id: "napkin-1"
    category: "napkin"
    position: [0.45, 0.65, 0.005]
    state: "folded"
  - id: "napkin-2"
    category: "napkin"
    position: [0.45, 0.65, 0.015]
    rests_on: "napkin-1"
    state: "folded"
  - id: "napkin-3"
    category: "napkin"
    position: [0.45, 0.65, 0.025]
    rests_on: "napkin-2"
    state: "folded"
  - id: "napkin-4"
    category: "napkin"
    position: [0.45, 0.65, 0.035]
    rests_on: "napkin-3"
    state: "folded"
  - id: "napkin-5"
    category: "napkin"
    position: [0.45, 0.65, 0.045]
    rests_on: "napkin-4"
    state: "folded"
  - id: "napkin-6"
    category: "napkin"
    position: [0.45, 0.65, 0.055]
    rests_on: "napkin-5"
    state: "folded"
