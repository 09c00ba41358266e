name: "r2-stacks-book-tower"
batch: "reading-r2"
style: "stacks-piles"
description: "On the desk there's a tower of five books, biggest at the bottom and each one smaller than the one below it. Going up, the colours are black, red, red, yellow, white. Someone has balanced a mug on top of the white one. Further right there's a second, shorter pile: a blue hardback with a green paperback lying on it. The desk lamp stands between the two piles, a little further back, and between you and the tall pile there's a pencil case."
requests:
  - text: "the biggest book"
    targets: ["bk-1"]
  - text: "a red book"
    targets: ["bk-2", "bk-3"]
  - text: "the mug"
    targets: ["mug-1"]
  - text: "the blue hardback"
    targets: ["bkr-1"]
objects:
  - id: "bk-1"
    category: "book"
    position: [-0.2, 0.5, 0.015]
    size: 5
    color: "black"
  - id: "bk-2"
    category: "book"
    position: [-0.2, 0.5, 0.045]
    rests_on: "bk-1"
    size: 4
    color: "red"
  - id: "bk-3"
    category: "book"
    position: [-0.2, 0.5, 0.075]
    rests_on: "bk-2"
    size: 3
    color: "red"
  - id: "bk-4"
    category: "book"
    position: [-0.2, 0.5, 0.105]
    rests_on: "bk-3"
    size: 2
    color: "yellow"
  - id: "bk-5"
    category: "book"
    position: [-0.2, 0.5, 0.135]
    rests_on: "bk-4"
    size: 1
    color: "white"
  - id: "mug-1"
    category: "mug"
    position: [-0.2, 0.5, 0.2]
    rests_on: "bk-5"
  - id: "bkr-1"
    category: "book"
    position: [0.25, 0.5, 0.015]
    color: "blue"
    kind: "hardback"
  - id: "bkr-2"
    category: "book"
    position: [0.25, 0.5, 0.045]
    rests_on: "bkr-1"
    color: "green"
    kind: "paperback"
  - id: "lamp-1"
    category: "lamp"
    position: [0.02, 0.58, 0.2]
  - id: "case-1"
    category: "pencil case"
    position: [-0.2, 0.25, 0.025]
