name: r7b-operator-notes-shop-counter
batch: "reading-r7b"
style: "operator-notes"
description: >
  Shop counter; the cashier stands on the far side. Near left: card reader.
  Near right: spare receipt roll. Middle: 3 paper bags in a row, L to R: bag
  A open and empty, bag B holding 2 oranges, bag C folded flat. Far left:
  cash tray. Far right: jar of mints, lid closed.
requests:
  - text: an orange
    targets: [orange-1, orange-2]
  - text: the bag with the oranges
    targets: [bag-2]
  - text: a paper bag
    targets: [bag-1, bag-2, bag-3]
  - text: the middle bag
    targets: [bag-2]
  - text: the mints
    targets: [jar-1]
  - text: pass the card reader
    targets: [card-reader-1]
objects:
  - id: card-reader-1
    category: card reader
    position: [-0.40, 0.15, 0.02]
  - id: roll-1
    category: receipt roll
    position: [0.40, 0.15, 0.03]
    state: spare
  - id: bag-1
    category: bag
    position: [-0.20, 0.40, 0.10]
    material: paper
    state: empty
  - id: bag-2
    category: bag
    position: [0.0, 0.40, 0.10]
    material: paper
  - id: orange-1
    category: orange
    position: [-0.02, 0.40, 0.04]
    in: bag-2
  - id: orange-2
    category: orange
    position: [0.02, 0.41, 0.04]
    in: bag-2
  - id: bag-3
    category: bag
    position: [0.22, 0.40, 0.003]
    material: paper
    state: folded
  - id: tray-1
    category: cash tray
    position: [-0.40, 0.70, 0.03]
  - id: jar-1
    category: jar
    position: [0.40, 0.70, 0.06]
    contents: mints
    state: closed
