name: r10b-operator-notes-shop-counter
batch: "reading-r10b"
style: "operator-notes"
description: >
  Shop counter, seen from the staff side. Till at back right. Front edge, left
  to right: card reader, spare receipt roll, ballpoint pen. Jar of lollipops
  back left, lid off. Service bell dead centre. Two flat paper bags, one on
  top of the other, just left of the bell; the upper one is the larger.
requests:
  - text: can I borrow the pen
    targets: [pen-1]
  - text: grab me a paper bag
    targets: [bag-1, bag-2]
  - text: the bottom bag
    targets: [bag-1]
  - text: the lollipops
    targets: [jar-1]
  - text: the receipt roll
    targets: [roll-1]
  - text: the card machine
    targets: [reader-1]
objects:
  - id: till-1
    category: till
    position: [0.4, 0.6, 0.1]
  - id: reader-1
    category: card reader
    position: [-0.3, 0.1, 0.02]
  - id: roll-1
    category: receipt roll
    position: [0.0, 0.1, 0.03]
    state: spare
  - id: pen-1
    category: pen
    position: [0.25, 0.1, 0.005]
    kind: ballpoint
  - id: jar-1
    category: jar
    position: [-0.4, 0.6, 0.1]
    contents: lollipops
    state: lid off
  - id: bell-1
    category: bell
    position: [0.0, 0.35, 0.03]
    kind: service
  - id: bag-1
    category: paper bag
    position: [-0.18, 0.35, 0.002]
    size: 1
    state: flat
  - id: bag-2
    category: paper bag
    position: [-0.18, 0.35, 0.005]
    rests_on: bag-1
    size: 2
    state: flat
