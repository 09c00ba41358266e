name: r14b-operator-notes-shop-counter
batch: "reading-r14b"
style: "operator-notes"
description: >-
  Shop counter, seen from staff side (customer side = far side). Right rear:
  card reader. Right front: cash tray, open. Centre: 3 paper bags stacked flat.
  Left rear: display box of lollipops, not counted. Front centre, at the near
  edge: one spare receipt roll. Between the bag stack and the card reader, left
  to right: roll of tape, pair of scissors.
requests:
  - text: the scissors
    targets: [scissors-1]
  - text: a paper bag
    targets: [bag-1, bag-2, bag-3]
  - text: the bottom bag
    targets: [bag-1]
  - text: the card reader
    targets: [card-reader-1]
  - text: the spare till roll
    targets: [receipt-roll-1]
  - text: the lollipop box
    targets: [box-1]
objects:
  - id: card-reader-1
    category: card reader
    position: [0.45, 0.60, 0.03]
  - id: cash-tray-1
    category: cash tray
    position: [0.45, 0.20, 0.03]
    state: open
  - id: bag-1
    category: bag
    position: [0.00, 0.40, 0.002]
    material: paper
  - id: bag-2
    category: bag
    position: [0.00, 0.40, 0.006]
    rests_on: bag-1
    material: paper
  - id: bag-3
    category: bag
    position: [0.00, 0.40, 0.010]
    rests_on: bag-2
    material: paper
  - id: box-1
    category: box
    position: [-0.45, 0.60, 0.08]
    kind: display
    contents: lollipops
  - id: receipt-roll-1
    category: receipt roll
    position: [0.00, 0.05, 0.03]
    state: spare
  - id: tape-1
    category: tape
    position: [0.18, 0.50, 0.02]
  - id: scissors-1
    category: scissors
    position: [0.30, 0.52, 0.01]
