name: r14b-brands-bathroom
batch: "reading-r14b"
style: "brands"
description: >-
  Bathroom shelf: tube of Colgate, Oral-B electric toothbrush, Gillette shaving
  foam, the blue tin of Nivea, a bottle of Head & Shoulders, two rolls of
  Charmin.
requests:
  - text: the Colgate
    targets: [tube-1]
  - text: the shampoo bottle
    targets: [bottle-1]
  - text: a roll of Charmin
    targets: [toilet-paper-1, toilet-paper-2]
  - text: the Nivea
    targets: [tin-1]
  - text: shaving foam please
    targets: [can-1]
  - text: my toothbrush
    targets: [toothbrush-1]
objects:
  - id: tube-1
    category: tube
    position: [-0.35, 0.20, 0.02]
    brand: colgate
  - id: toothbrush-1
    category: toothbrush
    position: [-0.20, 0.25, 0.10]
    brand: oral-b
    kind: electric
  - id: can-1
    category: can
    position: [-0.05, 0.25, 0.09]
    brand: gillette
    contents: shaving foam
  - id: tin-1
    category: tin
    position: [0.10, 0.20, 0.02]
    brand: nivea
    color: blue
  - id: bottle-1
    category: bottle
    position: [0.25, 0.25, 0.10]
    brand: head & shoulders
  - id: toilet-paper-1
    category: toilet paper
    position: [0.40, 0.25, 0.06]
    brand: charmin
  - id: toilet-paper-2
    category: toilet paper
    position: [0.52, 0.25, 0.06]
    brand: charmin
