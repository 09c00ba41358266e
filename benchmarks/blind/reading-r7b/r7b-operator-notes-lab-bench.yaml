name: r7b-operator-notes-lab-bench
batch: "reading-r7b"
style: "operator-notes"
description: >
  Lab bench 2, viewed from operator side. Front row, L to R: 250 mL beaker
  (empty), 500 mL beaker (approx. half full, blue liquid), glass pipette lying
  flat. Back left: test tube rack holding 4 tubes; L to R, tubes 1 and 2
  stoppered, tubes 3 and 4 open. Centre: petri dish with its lid on. Back
  right: white wash bottle, and a box of nitrile gloves behind it. Nothing
  else stacked.
requests:
  - text: the larger beaker
    targets: [beaker-2]
  - text: an open test tube
    targets: [tube-3, tube-4]
  - text: bring me the petri dish
    targets: [dish-1]
  - text: the leftmost stoppered tube
    targets: [tube-1]
  - text: gloves
    targets: [box-1]
  - text: the wash bottle
    targets: [bottle-1]
objects:
  - id: beaker-1
    category: beaker
    position: [-0.30, 0.15, 0.05]
    size: 250
    state: empty
  - id: beaker-2
    category: beaker
    position: [-0.10, 0.15, 0.06]
    size: 500
    state: half full
    contents: blue liquid
  - id: pipette-1
    category: pipette
    position: [0.15, 0.15, 0.005]
    material: glass
  - id: rack-1
    category: test tube rack
    position: [-0.35, 0.55, 0.05]
  - id: tube-1
    category: test tube
    position: [-0.41, 0.55, 0.07]
    in: rack-1
    state: stoppered
  - id: tube-2
    category: test tube
    position: [-0.37, 0.55, 0.07]
    in: rack-1
    state: stoppered
  - id: tube-3
    category: test tube
    position: [-0.33, 0.55, 0.07]
    in: rack-1
    state: open
  - id: tube-4
    category: test tube
    position: [-0.29, 0.55, 0.07]
    in: rack-1
    state: open
  - id: dish-1
    category: petri dish
    position: [0.0, 0.40, 0.006]
  - id: lid-1
    category: lid
    position: [0.0, 0.40, 0.014]
    rests_on: dish-1
  - id: bottle-1
    category: wash bottle
    position: [0.35, 0.50, 0.09]
    color: white
  - id: box-1
    category: box
    position: [0.35, 0.70, 0.05]
    contents: nitrile gloves
