name: "r2-brands-bedside"
batch: "reading-r2"
style: "brands"
description: "On my bedside table there's a paperback of Wolf Hall with my Kindle lying on top of it, a bottle of Evian next to them on the right, my iPhone in front of the bottle, a pair of Bose headphones at the back, and a box of Kleenex on the left."
requests:
  - text: "the book"
    targets: ["book-1"]
  - text: "something to read"
    targets: ["book-1", "kindle-1"]
  - text: "the water"
    targets: ["bottle-1"]
  - text: "my headphones"
    targets: ["headphones-1"]
objects:
  - id: "book-1"
    category: "book"
    position: [0.0, 0.22, 0.015]
    title: "wolf hall"
    kind: "paperback"
  - id: "kindle-1"
    category: "e-reader"
    position: [0.0, 0.22, 0.035]
    rests_on: "book-1"
    brand: "kindle"
  - id: "bottle-1"
    category: "bottle"
    position: [0.16, 0.25, 0.1]
    brand: "evian"
    contents: "water"
  - id: "phone-1"
    category: "phone"
    position: [0.16, 0.1, 0.005]
    brand: "iphone"
  - id: "headphones-1"
    category: "headphones"
    position: [0.05, 0.4, 0.04]
    brand: "bose"
  - id: "box-1"
    category: "box"
    position: [-0.18, 0.22, 0.05]
    brand: "kleenex"
    contents: "tissue"
