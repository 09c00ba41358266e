name: r9b-brands-bathroom
batch: "reading-r9b"
style: "brands"
description: >
  By the sink there's a tube of Colgate, a bottle of Head & Shoulders, a Gillette razor, a can of
  Nivea shaving foam and an Oral-B electric toothbrush. Also a pack of Kleenex.
requests:
  - text: the toothpaste
    targets: [tube-1]
  - text: the Nivea
    targets: [can-1]
  - text: a tissue box
    targets: [pack-1]
  - text: the shampoo
    targets: [bottle-1]
  - text: the Gillette
    targets: [razor-1]
objects:
  - {id: tube-1, category: tube, brand: colgate, contents: toothpaste, position: [-0.3, 0.2, 0.02]}
  - {id: bottle-1, category: bottle, brand: head & shoulders, position: [-0.15, 0.35, 0.1]}
  - {id: razor-1, category: razor, brand: gillette, position: [0.0, 0.15, 0.01]}
  - {id: can-1, category: can, brand: nivea, contents: shaving foam, position: [0.15, 0.35, 0.08]}
  - {id: brush-1, category: toothbrush, brand: oral-b, kind: electric, position: [0.3, 0.3, 0.1]}
  - {id: pack-1, category: tissues, brand: kleenex, position: [0.35, 0.1, 0.04]}
