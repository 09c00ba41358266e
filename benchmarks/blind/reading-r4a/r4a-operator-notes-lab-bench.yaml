name: r4a-operator-notes-lab-bench
batch: "reading-r4a"
style: "operator-notes"
description: >
  Bench 3, viewed from front edge. Front left: 250 ml glass beaker, empty.
  Directly behind it: test tube rack holding 4 tubes; tubes 1 and 2 (counting
  from left) contain clear liquid, tube 3 contains blue liquid, tube 4 is empty.
  Centre: digital scale, plastic weighing boat sitting on the pan. Right of the
  scale: white wash bottle. Back right corner: box of nitrile gloves, size M.
  Front right: lab notebook, closed, black pen lying on top of it.
requests:
  - text: "the tube with the blue liquid"
    targets: [tube-3]
  - text: "an empty test tube"
    targets: [tube-4]
  - text: "one of the tubes with clear liquid"
    targets: [tube-1, tube-2]
  - text: "get me the lab notebook"
    targets: [notebook-1]
  - text: "the weighing boat"
    targets: [boat-1]
  - text: "something empty I can pour into"
    targets: [beaker-1, tube-4]
objects:
  - id: beaker-1
    category: beaker
    position: [-0.4, 0.2, 0.05]
    capacity: "250 ml"
    material: glass
    state: empty
  - id: rack-1
    category: test tube rack
    position: [-0.4, 0.45, 0.05]
  - id: tube-1
    category: test tube
    position: [-0.46, 0.45, 0.07]
    in: rack-1
    contents: clear liquid
  - id: tube-2
    category: test tube
    position: [-0.42, 0.45, 0.07]
    in: rack-1
    contents: clear liquid
  - id: tube-3
    category: test tube
    position: [-0.38, 0.45, 0.07]
    in: rack-1
    contents: blue liquid
  - id: tube-4
    category: test tube
    position: [-0.34, 0.45, 0.07]
    in: rack-1
    state: empty
  - id: scale-1
    category: scale
    position: [0.0, 0.4, 0.03]
    kind: digital
  - id: boat-1
    category: weighing boat
    position: [0.0, 0.4, 0.065]
    rests_on: scale-1
    material: plastic
  - id: bottle-1
    category: wash bottle
    position: [0.25, 0.4, 0.09]
    color: white
  - id: box-1
    category: box
    position: [0.45, 0.7, 0.05]
    contents: nitrile gloves
    glove_size: m
  - id: notebook-1
    category: notebook
    position: [0.4, 0.15, 0.01]
    kind: lab
    state: closed
  - id: pen-1
    category: pen
    position: [0.4, 0.15, 0.025]
    rests_on: notebook-1
    color: black
