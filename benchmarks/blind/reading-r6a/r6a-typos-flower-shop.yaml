name: r6a-typos-flower-shop
batch: "reading-r6a"
style: "typos"
description: >
  Flower shop countr: bucket of red roses on the left, a vase of sunflowrs at the back, 3 spools of
  ribon in a row (left to rigth pink, white, gold), the big scisors, a roll of brown paper and the
  card machnie over on the right.
requests:
  - text: "the white ribbon"
    targets: [spool-2]
  - text: "some ribbon"
    targets: [spool-1, spool-2, spool-3]
  - text: "the roses"
    targets: [bucket-1]
  - text: "the scissors"
    targets: [scissors-1]
  - text: "the card machine"
    targets: [reader-1]
  - text: "some tulips"
    targets: []
  - text: "the ribbon in the middle"
    targets: [spool-2]
objects:
  - id: bucket-1
    category: bucket
    position: [-0.45, 0.4, 0.15]
    contents: red roses
  - id: vase-1
    category: vase
    position: [0.0, 0.7, 0.2]
    contents: sunflowers
  - id: spool-1
    category: spool
    position: [-0.1, 0.35, 0.03]
    contents: ribbon
    color: pink
  - id: spool-2
    category: spool
    position: [0.0, 0.35, 0.03]
    contents: ribbon
    color: white
  - id: spool-3
    category: spool
    position: [0.1, 0.35, 0.03]
    contents: ribbon
    color: gold
  - id: scissors-1
    category: scissors
    position: [0.2, 0.15, 0.01]
    size: big
  - id: roll-1
    category: roll
    position: [-0.2, 0.15, 0.05]
    contents: brown paper
  - id: reader-1
    category: card machine
    position: [0.45, 0.3, 0.03]
