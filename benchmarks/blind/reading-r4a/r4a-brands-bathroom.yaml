name: r4a-brands-bathroom
batch: "reading-r4a"
style: "brands"
description: >
  Bathroom counter, left to right: Listerine (the blue one, nearly full), a tube
  of Colgate squeezed flat, the Oral-B on its charger, a Gillette razor, a big
  tub of Nivea and a little one, and a bottle of Head & Shoulders at the end.
requests:
  - text: "the toothpaste"
    targets: [tube-1]
  - text: "the small Nivea"
    targets: [tub-2]
  - text: "a tub of Nivea"
    targets: [tub-1, tub-2]
  - text: "mouthwash"
    targets: [bottle-2]
  - text: "my toothbrush"
    targets: [toothbrush-1]
  - text: "the shampoo"
    targets: [bottle-1]
  - text: "the toothbrush charger"
    targets: [charger-1]
objects:
  - id: bottle-2
    category: bottle
    position: [-0.45, 0.5, 0.11]
    brand: listerine
    color: blue
    state: nearly full
  - id: tube-1
    category: tube
    position: [-0.3, 0.3, 0.015]
    brand: colgate
    state: squeezed flat
  - id: charger-1
    category: charger
    position: [-0.12, 0.5, 0.02]
  - id: toothbrush-1
    category: electric toothbrush
    position: [-0.12, 0.5, 0.12]
    rests_on: charger-1
    brand: oral-b
  - id: razor-1
    category: razor
    position: [0.05, 0.3, 0.01]
    brand: gillette
  - id: tub-1
    category: tub
    position: [0.2, 0.4, 0.04]
    brand: nivea
    size: 2
  - id: tub-2
    category: tub
    position: [0.3, 0.4, 0.025]
    brand: nivea
    size: 1
  - id: bottle-1
    category: bottle
    position: [0.45, 0.55, 0.1]
    brand: "head & shoulders"
