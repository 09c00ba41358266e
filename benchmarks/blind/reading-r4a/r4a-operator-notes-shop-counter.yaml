name: r4a-operator-notes-shop-counter
batch: "reading-r4a"
style: "operator-notes"
description: >
  Shop counter. Card reader at front centre. Till to the left of it, drawer
  closed. Right of the card reader: glass jar of lollipops, lid on. Behind the
  jar: 2 brown paper bags, folded flat, one on top of the other. Back left
  corner: spare roll of receipt paper, still in its wrapper. Front right corner:
  pen and notepad side by side, pen on the left.
requests:
  - text: "a paper bag"
    targets: [bag-1, bag-2]
  - text: "the top bag"
    targets: [bag-2]
  - text: "the lollipop jar"
    targets: [jar-1]
  - text: "the spare receipt roll"
    targets: [roll-1]
  - text: "pass me the pen"
    targets: [pen-1]
  - text: "a pair of scissors"
    targets: []
objects:
  - id: reader-1
    category: card reader
    position: [0.0, 0.2, 0.02]
  - id: till-1
    category: till
    position: [-0.3, 0.3, 0.1]
    drawer: closed
  - id: jar-1
    category: jar
    position: [0.2, 0.22, 0.08]
    material: glass
    contents: lollipops
    lid: "on"
  - id: bag-1
    category: paper bag
    position: [0.2, 0.45, 0.003]
    color: brown
    state: folded
  - id: bag-2
    category: paper bag
    position: [0.2, 0.45, 0.008]
    rests_on: bag-1
    color: brown
    state: folded
  - id: roll-1
    category: receipt roll
    position: [-0.45, 0.65, 0.04]
    kind: spare
    state: wrapped
  - id: pen-1
    category: pen
    position: [0.4, 0.12, 0.005]
  - id: notepad-1
    category: notepad
    position: [0.5, 0.12, 0.005]
