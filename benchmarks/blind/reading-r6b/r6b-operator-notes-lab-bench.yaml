name: r6b-operator-notes-lab-bench
batch: "reading-r6b"
style: "operator-notes"
description: >
  Bench 2, viewed from front edge. Far left, front: 1x 250 ml glass beaker,
  empty. Centre back: plastic test tube rack holding 4 tubes; left to right:
  clear liquid, clear liquid, blue liquid, empty. Right of rack, back: wash
  bottle, white, labelled ETHANOL. Front centre: micropipette lying flat, tip
  pointing right. Front right: lab notebook, closed, black pen lying on top of
  it. Far right, back: box of nitrile gloves.
requests:
  - text: the third test tube from the left
    targets: [tube-3]
  - text: a test tube with clear liquid in it
    targets: [tube-1, tube-2]
  - text: give me something empty
    targets: [beaker-1, tube-4]
  - text: the ethanol
    targets: [bottle-1]
  - text: the notebook
    targets: [notebook-1]
  - text: a pair of gloves
    targets: [box-1]
objects:
  - id: beaker-1
    category: beaker
    position: [-0.55, 0.12, 0.05]
    material: glass
    capacity: 250 ml
    state: empty
  - id: rack-1
    category: test tube rack
    position: [0.00, 0.55, 0.04]
    material: plastic
  - id: tube-1
    category: test tube
    position: [-0.06, 0.55, 0.07]
    in: rack-1
    contents: clear liquid
  - id: tube-2
    category: test tube
    position: [-0.02, 0.55, 0.07]
    in: rack-1
    contents: clear liquid
  - id: tube-3
    category: test tube
    position: [0.02, 0.55, 0.07]
    in: rack-1
    contents: blue liquid
  - id: tube-4
    category: test tube
    position: [0.06, 0.55, 0.07]
    in: rack-1
    state: empty
  - id: bottle-1
    category: wash bottle
    position: [0.22, 0.55, 0.09]
    color: white
    label: ethanol
  - id: pipette-1
    category: micropipette
    position: [0.00, 0.14, 0.015]
  - id: notebook-1
    category: notebook
    position: [0.35, 0.14, 0.01]
    kind: lab
    state: closed
  - id: pen-1
    category: pen
    position: [0.35, 0.14, 0.025]
    rests_on: notebook-1
    color: black
  - id: box-1
    category: box
    position: [0.55, 0.58, 0.05]
    contents: nitrile gloves
