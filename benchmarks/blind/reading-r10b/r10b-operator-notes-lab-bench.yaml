name: r10b-operator-notes-lab-bench
batch: "reading-r10b"
style: "operator-notes"
description: >
  Bench 2, viewed from the front edge. Front row, left to right: 250 ml
  beaker, empty; 100 ml beaker, half full of clear liquid; wash bottle. Back
  left: test tube rack holding four tubes, slot 1 leftmost; slots 1 and 2
  blue caps, slots 3 and 4 red caps. Back right: digital balance with a
  weighing boat sitting on the pan. Centre, between the rows: box of nitrile
  gloves, flap open.
requests:
  - text: give me the bigger beaker
    targets: [beaker-1]
  - text: a tube with a red cap
    targets: [tube-3, tube-4]
  - text: the second tube from the left
    targets: [tube-2]
  - text: the weighing boat
    targets: [boat-1]
  - text: bring the balance over here
    targets: [balance-1]
  - text: I need gloves
    targets: [box-1]
objects:
  - id: beaker-1
    category: beaker
    position: [-0.3, 0.15, 0.06]
    size: 250
    capacity: 250 ml
    state: empty
  - id: beaker-2
    category: beaker
    position: [0.0, 0.15, 0.045]
    size: 100
    capacity: 100 ml
    state: half full
    contents: clear liquid
  - id: bottle-1
    category: wash bottle
    position: [0.3, 0.15, 0.09]
  - id: rack-1
    category: test tube rack
    position: [-0.3, 0.65, 0.04]
  - id: tube-1
    category: test tube
    position: [-0.36, 0.65, 0.06]
    in: rack-1
    cap: blue
    slot: 1
  - id: tube-2
    category: test tube
    position: [-0.32, 0.65, 0.06]
    in: rack-1
    cap: blue
    slot: 2
  - id: tube-3
    category: test tube
    position: [-0.28, 0.65, 0.06]
    in: rack-1
    cap: red
    slot: 3
  - id: tube-4
    category: test tube
    position: [-0.24, 0.65, 0.06]
    in: rack-1
    cap: red
    slot: 4
  - id: balance-1
    category: balance
    position: [0.3, 0.65, 0.04]
    kind: digital
  - id: boat-1
    category: weighing boat
    position: [0.3, 0.65, 0.085]
    rests_on: balance-1
  - id: box-1
    category: box
    position: [0.0, 0.4, 0.05]
    contents: nitrile gloves
    state: open
