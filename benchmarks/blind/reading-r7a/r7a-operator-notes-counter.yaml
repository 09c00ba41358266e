name: r7a-operator-notes-counter
batch: "reading-r7a"
style: "operator-notes"
description: >
  Shop counter. Operator is on the till side; customer side is the far edge.
  Near left: card reader. Near right: spare roll of receipt paper.
  Middle: 3 paper bags, folded flat, stacked; top bag has the shop logo printed on it, the two under it are plain.
  Along the back edge, left to right: charity tin, bowl of mints, small cactus in a pot.
requests:
  - text: the bag with the logo
    targets: [bag-3]
  - text: I need a plain bag
    targets: [bag-1, bag-2]
  - text: pass me the card reader
    targets: [reader-1]
  - text: the mints
    targets: [bowl-1]
  - text: the charity tin
    targets: [tin-1]
  - text: the bottom bag
    targets: [bag-1]
objects:
  - id: reader-1
    category: card reader
    position: [-0.40, 0.10, 0.02]
  - id: roll-1
    category: roll
    contents: receipt paper
    state: spare
    position: [0.40, 0.10, 0.04]
  - id: bag-1
    category: paper bag
    state: folded
    pattern: plain
    position: [0.00, 0.35, 0.003]
  - id: bag-2
    category: paper bag
    state: folded
    pattern: plain
    position: [0.00, 0.35, 0.009]
    rests_on: bag-1
  - id: bag-3
    category: paper bag
    state: folded
    pattern: logo
    position: [0.00, 0.35, 0.015]
    rests_on: bag-2
  - id: tin-1
    category: tin
    kind: charity
    position: [-0.30, 0.70, 0.07]
  - id: bowl-1
    category: bowl
    contents: mints
    position: [0.00, 0.70, 0.03]
  - id: pot-1
    category: pot
    position: [0.30, 0.70, 0.04]
  - id: cactus-1
    category: cactus
    position: [0.30, 0.70, 0.10]
    in: pot-1
