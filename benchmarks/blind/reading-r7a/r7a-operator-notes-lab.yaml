name: r7a-operator-notes-lab
batch: "reading-r7a"
style: "operator-notes"
description: >
  Lab bench, viewed from operator side. Front row, L to R: blue pipette, 50 mL beaker (empty), 250 mL beaker with clear liquid.
  Back left: test tube rack holding 4 tubes; tubes 1 and 2 (counting from left) contain red liquid, tubes 3 and 4 empty.
  Back right: lab notebook, closed, black pen lying on it.
  Centre, between the rows: box of nitrile gloves.
requests:
  - text: a tube with the red stuff in it
    targets: [tube-1, tube-2]
  - text: the small beaker
    targets: [beaker-1]
  - text: give me an empty test tube
    targets: [tube-3, tube-4]
  - text: the notebook
    targets: [notebook-1]
  - text: second tube from the left
    targets: [tube-2]
  - text: anything that's empty
    targets: [beaker-1, tube-3, tube-4]
  - text: gloves please
    targets: [box-1]
objects:
  - id: pipette-1
    category: pipette
    color: blue
    position: [-0.30, 0.10, 0.01]
  - id: beaker-1
    category: beaker
    volume: 50 ml
    size: 1
    state: empty
    position: [0.00, 0.10, 0.03]
  - id: beaker-2
    category: beaker
    volume: 250 ml
    size: 2
    contents: clear liquid
    position: [0.30, 0.10, 0.05]
  - id: rack-1
    category: test tube rack
    position: [-0.30, 0.60, 0.04]
  - id: tube-1
    category: test tube
    contents: red liquid
    position: [-0.36, 0.60, 0.07]
    in: rack-1
  - id: tube-2
    category: test tube
    contents: red liquid
    position: [-0.32, 0.60, 0.07]
    in: rack-1
  - id: tube-3
    category: test tube
    state: empty
    position: [-0.28, 0.60, 0.07]
    in: rack-1
  - id: tube-4
    category: test tube
    state: empty
    position: [-0.24, 0.60, 0.07]
    in: rack-1
  - id: notebook-1
    category: notebook
    kind: lab
    state: closed
    position: [0.30, 0.60, 0.01]
  - id: pen-1
    category: pen
    color: black
    position: [0.30, 0.60, 0.025]
    rests_on: notebook-1
  - id: box-1
    category: box
    contents: nitrile gloves
    position: [0.00, 0.35, 0.05]
