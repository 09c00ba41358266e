name: r6a-brands-bathroom-shelf
batch: "reading-r6a"
style: "brands"
description: >
  Bathroom shelf has a tube of Colgate, a bottle of Head & Shoulders, a Gillette razor, the blue
  tin of Nivea, a box of Kleenex, a bar of Dove and a bottle of Listerine, the green one.
requests:
  - text: "the Colgate"
    targets: [tube-1]
  - text: "the shampoo"
    targets: [bottle-1]
  - text: "a bottle"
    targets: [bottle-1, bottle-2]
  - text: "a tissue"
    targets: [box-1]
  - text: "the Nivea"
    targets: [tin-1]
  - text: "my Oral-B toothbrush"
    targets: []
  - text: "the Gillette"
    targets: [razor-1]
objects:
  - id: tube-1
    category: tube
    position: [-0.4, 0.3, 0.02]
    brand: colgate
  - id: bottle-1
    category: bottle
    position: [-0.25, 0.3, 0.1]
    brand: "head & shoulders"
  - id: razor-1
    category: razor
    position: [-0.1, 0.25, 0.01]
    brand: gillette
  - id: tin-1
    category: tin
    position: [0.02, 0.3, 0.02]
    brand: nivea
    color: blue
  - id: box-1
    category: box
    position: [0.18, 0.3, 0.05]
    brand: kleenex
  - id: soap-1
    category: soap
    position: [0.3, 0.25, 0.015]
    brand: dove
    kind: bar
  - id: bottle-2
    category: bottle
    position: [0.42, 0.3, 0.1]
    brand: listerine
    color: green
