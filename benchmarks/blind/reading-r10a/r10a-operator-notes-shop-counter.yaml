name: r10a-operator-notes-shop-counter
batch: "reading-r10a"
style: "operator-notes"
description: >
  Shop counter, seen from the till side. Card reader front centre. Spare receipt roll
  immediately right of the card reader. Service bell front left. Order book left of centre,
  closed, with two pens lying on it: black one nearer, red one further back. Jar of lollipops
  back left corner, lid off. Barcode scanner back right.
requests:
  - text: the red pen
    targets: [pen-2]
  - text: any pen will do
    targets: [pen-1, pen-2]
  - text: the order book
    targets: [book-1]
  - text: pass me the lollipop jar
    targets: [jar-1]
  - text: the bell
    targets: [bell-1]
  - text: scanner
    targets: [scanner-1]
objects:
  - id: reader-1
    category: card reader
    position: [0.0, 0.15, 0.02]
  - id: roll-1
    category: receipt roll
    position: [0.15, 0.15, 0.04]
    state: spare
  - id: bell-1
    category: bell
    position: [-0.45, 0.12, 0.03]
  - id: book-1
    category: order book
    position: [-0.2, 0.36, 0.01]
    state: closed
  - id: pen-1
    category: pen
    position: [-0.2, 0.32, 0.025]
    rests_on: book-1
    color: black
  - id: pen-2
    category: pen
    position: [-0.2, 0.4, 0.025]
    rests_on: book-1
    color: red
  - id: jar-1
    category: jar
    position: [-0.45, 0.66, 0.09]
    contents: lollipops
    state: "lid off"
  - id: scanner-1
    category: barcode scanner
    position: [0.45, 0.66, 0.06]
