name: r7b-brands-bathroom
batch: "reading-r7b"
style: "brands"
description: >
  Bathroom counter: a tube of Colgate with the cap on, a Gillette razor, a big
  bottle of Head & Shoulders, the blue tin of Nivea, a box of Kleenex and an
  Oral-B toothbrush. There's a bar of Dove on the soap dish by the tap.
requests:
  - text: the toothpaste
    targets: [tube-1]
  - text: the Nivea
    targets: [tin-1]
  - text: a tissue
    targets: [box-1]
  - text: the Dove
    targets: [soap-1]
  - text: the shampoo
    targets: [bottle-1]
  - text: my Gillette
    targets: [razor-1]
objects:
  - id: tube-1
    category: tube
    position: [-0.30, 0.20, 0.015]
    brand: colgate
    contents: toothpaste
    state: cap on
  - id: razor-1
    category: razor
    position: [-0.15, 0.15, 0.01]
    brand: gillette
  - id: bottle-1
    category: bottle
    position: [0.35, 0.45, 0.12]
    brand: "head & shoulders"
  - id: tin-1
    category: tin
    position: [0.10, 0.30, 0.02]
    brand: nivea
    color: blue
  - id: box-1
    category: box
    position: [-0.35, 0.55, 0.06]
    brand: kleenex
    contents: tissues
  - id: toothbrush-1
    category: toothbrush
    position: [-0.20, 0.25, 0.01]
    brand: oral-b
  - id: dish-1
    category: soap dish
    position: [0.05, 0.60, 0.01]
  - id: soap-1
    category: soap
    position: [0.05, 0.60, 0.035]
    rests_on: dish-1
    brand: dove
    kind: bar
