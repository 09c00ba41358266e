name: r9a-operator-notes-shop
batch: "reading-r9a"
style: "operator-notes"
description: >
  Shop counter. Till at far left. Card reader right of till. Counter centre, front: 3 paper bags, folded flat,
  stacked. On top of the bag stack: receipt roll. Centre back: jar of lollipops. Right side, front
  to back: calculator, pen, roll of tape.
requests:
  - text: the receipt roll
    targets: [roll-1]
  - text: a paper bag
    targets: [bag-1, bag-2, bag-3]
  - text: the bottom bag
    targets: [bag-1]
  - text: the frontmost thing on the right
    targets: [calc-1]
  - text: the lollipop jar
    targets: [jar-1]
objects:
  - id: till-1
    category: till
    position: [-0.60, 0.30, 0.10]
  - id: reader-1
    category: card reader
    position: [-0.40, 0.30, 0.03]
  - id: bag-1
    category: paper bag
    position: [0.0, 0.15, 0.002]
    state: folded flat
  - id: bag-2
    category: paper bag
    position: [0.0, 0.15, 0.004]
    rests_on: bag-1
    state: folded flat
  - id: bag-3
    category: paper bag
    position: [0.0, 0.15, 0.006]
    rests_on: bag-2
    state: folded flat
  - id: roll-1
    category: receipt roll
    position: [0.0, 0.15, 0.03]
    rests_on: bag-3
  - id: jar-1
    category: jar
    position: [0.0, 0.50, 0.10]
    contents: lollipops
  - id: calc-1
    category: calculator
    position: [0.45, 0.12, 0.01]
  - id: pen-1
    category: pen
    position: [0.45, 0.30, 0.01]
  - id: tape-1
    category: roll of tape
    position: [0.45, 0.48, 0.03]
