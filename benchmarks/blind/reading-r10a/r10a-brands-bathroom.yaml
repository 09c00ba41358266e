name: r10a-brands-bathroom
batch: "reading-r10a"
style: "brands"
description: >
  By the basin there's a tube of Colgate, the Oral-B electric toothbrush on its charger, a bar
  of Dove, a bottle of Head & Shoulders, a blue tin of Nivea, a Gillette razor and a pack of
  Kleenex.
requests:
  - text: the toothpaste please
    targets: [tube-1]
  - text: pass me the Nivea
    targets: [tin-1]
  - text: the soap
    targets: [soap-1]
  - text: shampoo
    targets: [bottle-1]
  - text: the Gillette
    targets: [razor-1]
  - text: a tissue
    targets: [pack-1]
objects:
  - id: tube-1
    category: tube
    position: [-0.4, 0.3, 0.015]
    brand: colgate
  - id: charger-1
    category: charger
    position: [-0.2, 0.5, 0.02]
  - id: toothbrush-1
    category: toothbrush
    position: [-0.2, 0.5, 0.12]
    rests_on: charger-1
    brand: oral-b
    kind: electric
  - id: soap-1
    category: soap
    position: [0.0, 0.3, 0.015]
    brand: dove
  - id: bottle-1
    category: bottle
    position: [0.15, 0.55, 0.1]
    brand: "head & shoulders"
  - id: tin-1
    category: tin
    position: [0.25, 0.3, 0.02]
    brand: nivea
    color: blue
  - id: razor-1
    category: razor
    position: [0.38, 0.2, 0.01]
    brand: gillette
  - id: pack-1
    category: pack
    position: [0.42, 0.5, 0.02]
    brand: kleenex
