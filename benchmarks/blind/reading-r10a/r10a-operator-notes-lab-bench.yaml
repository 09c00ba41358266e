name: r10a-operator-notes-lab-bench
batch: "reading-r10a"
style: "operator-notes"
description: >
  Bench 3, viewed from operator side. Front row, left to right: P200 pipette lying flat;
  250 mL beaker, empty; 100 mL beaker with approx. 60 mL blue solution. Back left: white
  tube rack holding four 1.5 mL tubes, labelled A to D from left to right; tube C capped,
  other three open. Back centre: digital timer. Back right: wash bottle labelled ETHANOL,
  with a box of nitrile gloves (size M) directly in front of it.
requests:
  - text: the bigger beaker
    targets: [beaker-1]
  - text: a beaker
    targets: [beaker-1, beaker-2]
  - text: tube C
    targets: [tube-3]
  - text: give me an open tube
    targets: [tube-1, tube-2, tube-4]
  - text: the ethanol
    targets: [bottle-1]
  - text: gloves please
    targets: [box-1]
  - text: the timer
    targets: [timer-1]
objects:
  - id: pipette-1
    category: pipette
    position: [-0.35, 0.15, 0.01]
    model: p200
  - id: beaker-1
    category: beaker
    position: [-0.05, 0.15, 0.06]
    size: 250
    state: empty
  - id: beaker-2
    category: beaker
    position: [0.2, 0.15, 0.04]
    size: 100
    contents: blue solution
  - id: rack-1
    category: tube rack
    position: [-0.35, 0.6, 0.03]
    color: white
  - id: tube-1
    category: tube
    position: [-0.41, 0.6, 0.04]
    in: rack-1
    label: a
    state: open
  - id: tube-2
    category: tube
    position: [-0.37, 0.6, 0.04]
    in: rack-1
    label: b
    state: open
  - id: tube-3
    category: tube
    position: [-0.33, 0.6, 0.04]
    in: rack-1
    label: c
    state: capped
  - id: tube-4
    category: tube
    position: [-0.29, 0.6, 0.04]
    in: rack-1
    label: d
    state: open
  - id: timer-1
    category: timer
    position: [0.0, 0.6, 0.02]
    kind: digital
  - id: bottle-1
    category: wash bottle
    position: [0.4, 0.68, 0.09]
    label: ethanol
  - id: box-1
    category: box
    position: [0.4, 0.52, 0.05]
    contents: nitrile gloves
    glove_size: m
