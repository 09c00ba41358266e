name: r7a-brands-bathroom
batch: "reading-r7a"
style: "brands"
description: >
  By the basin there's a tube of Colgate, a Gillette razor and a bottle of Head & Shoulders.
  Next to those sit a blue Nivea tin and a bar of Dove, and at the back an Oral-B electric toothbrush stands on its charger.
requests:
  - text: pass the toothpaste
    targets: [tube-1]
  - text: the Gillette
    targets: [razor-1]
  - text: can I have the shampoo
    targets: [bottle-1]
  - text: the soap
    targets: [soap-1]
  - text: my toothbrush
    targets: [toothbrush-1]
  - text: the Nivea
    targets: [tin-1]
objects:
  - id: tube-1
    category: tube
    brand: colgate
    position: [-0.30, 0.20, 0.02]
  - id: razor-1
    category: razor
    brand: gillette
    position: [-0.15, 0.20, 0.01]
  - id: bottle-1
    category: bottle
    brand: "head & shoulders"
    position: [0.00, 0.25, 0.10]
  - id: tin-1
    category: tin
    brand: nivea
    color: blue
    position: [0.15, 0.20, 0.02]
  - id: soap-1
    category: soap
    brand: dove
    kind: bar
    position: [0.30, 0.20, 0.02]
  - id: charger-1
    category: charger
    position: [0.10, 0.55, 0.02]
  - id: toothbrush-1
    category: toothbrush
    brand: oral-b
    kind: electric
    position: [0.10, 0.55, 0.12]
    rests_on: charger-1
