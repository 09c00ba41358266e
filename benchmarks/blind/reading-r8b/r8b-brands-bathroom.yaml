name: r8b-brands-bathroom
batch: "reading-r8b"
style: "brands"
description: >
  Bathroom side table has a tube of Colgate, an Oral-B electric toothbrush,
  Head & Shoulders in the big bottle, a can of Gillette shaving foam, Nivea in
  the blue tin, and a pack of Kleenex. There's also a plain black comb, no
  brand.
requests:
  - text: the toothpaste
    targets: [tube-1]
  - text: the shampoo
    targets: [bottle-1]
  - text: pass me the Nivea
    targets: [tin-1]
  - text: the shaving foam
    targets: [can-1]
  - text: a tissue
    targets: [pack-1]
  - text: the mouthwash
    targets: []
objects:
  - id: tube-1
    category: tube
    brand: colgate
    position: [-0.3, 0.2, 0.015]
  - id: toothbrush-1
    category: toothbrush
    brand: oral-b
    kind: electric
    position: [-0.15, 0.35, 0.1]
  - id: bottle-1
    category: bottle
    brand: "head & shoulders"
    size: big
    position: [0.05, 0.45, 0.12]
  - id: can-1
    category: can
    brand: gillette
    contents: shaving foam
    position: [0.2, 0.45, 0.1]
  - id: tin-1
    category: tin
    brand: nivea
    color: blue
    position: [0.3, 0.2, 0.02]
  - id: pack-1
    category: pack
    brand: kleenex
    position: [0.0, 0.15, 0.03]
  - id: comb-1
    category: comb
    color: black
    kind: plain
    position: [-0.4, 0.1, 0.005]
