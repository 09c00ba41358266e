name: r6b-brands-bathroom
batch: "reading-r6b"
style: "brands"
description: >
  Bathroom counter, left to right, roughly: a tube of Colgate squeezed flat in
  the middle (typical), a Gillette razor, a big bottle of Head & Shoulders and a
  travel-size Head & Shoulders next to it, the blue Nivea tin, a bottle of
  Listerine, and an Oral-B electric toothbrush standing on its charger.
requests:
  - text: the Head & Shoulders
    targets: [bottle-1, bottle-2]
  - text: the small shampoo
    targets: [bottle-2]
  - text: mouthwash
    targets: [bottle-3]
  - text: the toothpaste
    targets: [tube-1]
  - text: the Dove soap
    targets: []
  - text: my toothbrush
    targets: [toothbrush-1]
objects:
  - id: tube-1
    category: tube
    position: [-0.50, 0.25, 0.015]
    brand: colgate
    state: squeezed
  - id: razor-1
    category: razor
    position: [-0.35, 0.25, 0.01]
    brand: gillette
  - id: bottle-1
    category: bottle
    position: [-0.18, 0.30, 0.12]
    brand: "head & shoulders"
    size: 2
  - id: bottle-2
    category: bottle
    position: [-0.06, 0.30, 0.07]
    brand: "head & shoulders"
    kind: travel-size
    size: 1
  - id: tin-1
    category: tin
    position: [0.08, 0.25, 0.02]
    brand: nivea
    color: blue
  - id: bottle-3
    category: bottle
    position: [0.22, 0.30, 0.11]
    brand: listerine
  - id: charger-1
    category: charger
    position: [0.40, 0.30, 0.02]
  - id: toothbrush-1
    category: toothbrush
    position: [0.40, 0.30, 0.14]
    rests_on: charger-1
    brand: oral-b
    kind: electric
