name: r12a-brands-bathroom
batch: "reading-r12a"
style: "brands"
description: >
  Round the sink there's a tube of Colgate, the Oral-B electric toothbrush,
  Nivea cream in the blue tin, a bottle of Head & Shoulders and a Gillette
  razor. Then two bottles of Dove body wash, one full and one that's almost
  empty.
requests:
  - text: the Colgate
    targets: [tube-1]
  - text: the Dove that's nearly finished
    targets: [bottle-3]
  - text: a bottle of Dove
    targets: [bottle-2, bottle-3]
  - text: pass me the razor
    targets: [razor-1]
  - text: the Nivea
    targets: [tin-1]
  - text: the Listerine
    targets: []
objects:
  - id: tube-1
    category: tube
    position: [-0.3, 0.3, 0.015]
    brand: colgate
    contents: toothpaste
  - id: toothbrush-1
    category: toothbrush
    position: [-0.2, 0.4, 0.1]
    brand: oral-b
    kind: electric
  - id: tin-1
    category: tin
    position: [-0.05, 0.35, 0.02]
    brand: nivea
    color: blue
    contents: cream
  - id: bottle-1
    category: bottle
    position: [0.1, 0.45, 0.1]
    brand: "head & shoulders"
  - id: razor-1
    category: razor
    position: [0.2, 0.2, 0.01]
    brand: gillette
  - id: bottle-2
    category: bottle
    position: [0.32, 0.45, 0.1]
    brand: dove
    contents: body wash
    state: full
  - id: bottle-3
    category: bottle
    position: [0.42, 0.45, 0.1]
    brand: dove
    contents: body wash
    state: almost empty
