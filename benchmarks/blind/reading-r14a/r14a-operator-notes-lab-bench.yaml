name: r14a-operator-notes-lab-bench
batch: "reading-r14a"
style: "operator-notes"
description: >
  Bench 3, viewed from the operator side. Back row, left to right: 250 ml
  beaker (empty), 600 ml beaker (approx. half full, blue solution), 100 ml
  graduated cylinder. Front left: test tube rack holding 4 tubes; positions 1
  and 2 (from left) stoppered, 3 and 4 open. Front centre: hot plate, switched
  off. Front right: box of nitrile gloves, with a wash bottle immediately
  behind it. Nothing else on the bench.
requests:
  - text: the bigger beaker
    targets: [beaker-2]
  - text: a beaker
    targets: [beaker-1, beaker-2]
  - text: one of the open test tubes
    targets: [tube-3, tube-4]
  - text: a test tube
    targets: [tube-1, tube-2, tube-3, tube-4]
  - text: the wash bottle
    targets: [bottle-1]
  - text: pass me the bunsen burner
    targets: []
objects:
  - id: beaker-1
    category: beaker
    position: [-0.35, 0.55, 0.045]
    capacity: 250 ml
    size: 1
    state: empty
  - id: beaker-2
    category: beaker
    position: [-0.05, 0.55, 0.065]
    capacity: 600 ml
    size: 2
    contents: blue solution
    state: half full
  - id: cylinder-1
    category: graduated cylinder
    position: [0.25, 0.55, 0.12]
    capacity: 100 ml
  - id: rack-1
    category: test tube rack
    position: [-0.35, 0.20, 0.04]
  - id: tube-1
    category: test tube
    position: [-0.41, 0.20, 0.07]
    in: rack-1
    state: stoppered
  - id: tube-2
    category: test tube
    position: [-0.37, 0.20, 0.07]
    in: rack-1
    state: stoppered
  - id: tube-3
    category: test tube
    position: [-0.33, 0.20, 0.07]
    in: rack-1
    state: open
  - id: tube-4
    category: test tube
    position: [-0.29, 0.20, 0.07]
    in: rack-1
    state: open
  - id: hotplate-1
    category: hot plate
    position: [0.0, 0.20, 0.05]
    state: "off"
  - id: box-1
    category: box
    position: [0.35, 0.15, 0.05]
    contents: nitrile gloves
  - id: bottle-1
    category: wash bottle
    position: [0.35, 0.30, 0.09]
