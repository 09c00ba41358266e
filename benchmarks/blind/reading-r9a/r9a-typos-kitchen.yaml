name: r9a-typos-kitchen
batch: "reading-r9a"
style: "typos"
description: >
  theres a teapot on teh table with a knitted cosy on it, two cups and sacuers, a plate of bisuits
  (choclate and plain) and a milk jug. teh sugar bowl is on the rigth, its got a spoon stuck in it.
requests:
  - text: the teapot
    targets: [teapot-1]
  - text: a cup
    targets: [cup-1, cup-2]
  - text: a chocolate biscuit
    targets: [biscuit-1]
  - text: a biscuit
    targets: [biscuit-1, biscuit-2]
  - text: the sugar spoon
    targets: [spoon-1]
  - text: the milk
    targets: [jug-1]
objects:
  - id: teapot-1
    category: teapot
    position: [0.0, 0.40, 0.10]
  - id: cosy-1
    category: tea cosy
    position: [0.0, 0.40, 0.14]
    rests_on: teapot-1
    kind: knitted
  - id: saucer-1
    category: saucer
    position: [-0.30, 0.20, 0.01]
  - id: cup-1
    category: cup
    position: [-0.30, 0.20, 0.05]
    rests_on: saucer-1
  - id: saucer-2
    category: saucer
    position: [-0.15, 0.20, 0.01]
  - id: cup-2
    category: cup
    position: [-0.15, 0.20, 0.05]
    rests_on: saucer-2
  - id: plate-1
    category: plate
    position: [0.10, 0.15, 0.01]
  - id: biscuit-1
    category: biscuit
    position: [0.08, 0.15, 0.02]
    rests_on: plate-1
    flavor: chocolate
  - id: biscuit-2
    category: biscuit
    position: [0.12, 0.15, 0.02]
    rests_on: plate-1
    flavor: plain
  - id: jug-1
    category: milk jug
    position: [-0.10, 0.45, 0.06]
    contents: milk
  - id: bowl-1
    category: sugar bowl
    position: [0.40, 0.30, 0.04]
    contents: sugar
  - id: spoon-1
    category: spoon
    position: [0.40, 0.30, 0.06]
    in: bowl-1
