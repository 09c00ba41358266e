name: r11a-operator-notes-lab
batch: "reading-r11a"
style: "operator-notes"
description: >
  Bench 2, viewed from operator side. Front left: 250 ml glass beaker, empty.
  Directly behind beaker: test tube rack holding 3 test tubes; left and middle tubes
  capped, right tube uncapped. Centre front: digital scale, powered off, plastic weigh
  boat on the pan. Right side, back: wash bottle labelled ethanol. Right side, front:
  box of nitrile gloves, lid open. Far back, centre: lab notebook, closed, one pen
  lying on top of it.
requests:
  - text: "the uncapped test tube"
    targets: [tube-3]
  - text: "a capped tube"
    targets: [tube-1, tube-2]
  - text: "a test tube"
    targets: [tube-1, tube-2, tube-3]
  - text: "hand me the weigh boat"
    targets: [weighboat-1]
  - text: "the scale"
    targets: [scale-1]
  - text: "the ethanol"
    targets: [bottle-1]
  - text: "the lab notebook"
    targets: [notebook-1]
objects:
  - id: beaker-1
    category: beaker
    position: [-0.45, 0.15, 0.05]
    material: glass
    volume: 250 ml
    state: empty
  - id: rack-1
    category: test tube rack
    position: [-0.45, 0.35, 0.04]
  - id: tube-1
    category: test tube
    position: [-0.49, 0.35, 0.07]
    in: rack-1
    state: capped
  - id: tube-2
    category: test tube
    position: [-0.45, 0.35, 0.07]
    in: rack-1
    state: capped
  - id: tube-3
    category: test tube
    position: [-0.41, 0.35, 0.07]
    in: rack-1
    state: uncapped
  - id: scale-1
    category: scale
    position: [0.0, 0.15, 0.02]
    kind: digital
    state: "off"
  - id: weighboat-1
    category: weigh boat
    position: [0.0, 0.15, 0.045]
    rests_on: scale-1
    material: plastic
  - id: bottle-1
    category: wash bottle
    position: [0.45, 0.6, 0.1]
    contents: ethanol
  - id: box-1
    category: box
    position: [0.45, 0.15, 0.05]
    contents: nitrile gloves
    state: open
  - id: notebook-1
    category: notebook
    position: [0.0, 0.7, 0.01]
    kind: lab
    state: closed
  - id: pen-1
    category: pen
    position: [0.0, 0.7, 0.025]
    rests_on: notebook-1
