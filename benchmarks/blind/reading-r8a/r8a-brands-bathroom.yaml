name: r8a-brands-bathroom
batch: "reading-r8a"
style: "brands"
description: >
  On the little bathroom table, left to right along the back: a bottle of Head & Shoulders, two bottles of
  Dove body wash, and a can of Gillette shaving foam. In front of those there's a tube of Colgate
  lying flat, my Oral-B electric toothbrush, a little blue Nivea tin, and a box of Kleenex on the
  right.
requests:
  - text: the toothpaste
    targets: [tube-1]
  - text: a bottle of Dove
    targets: [bottle-2, bottle-3]
  - text: hand me a bottle
    targets: [bottle-1, bottle-2, bottle-3]
  - text: the shampoo
    targets: [bottle-1]
  - text: can I get a tissue, the box
    targets: [box-1]
  - text: the Nivea
    targets: [tin-1]
objects:
  - {id: bottle-1, category: bottle, position: [-0.35, 0.50, 0.10], brand: "head & shoulders"}
  - {id: bottle-2, category: bottle, position: [-0.15, 0.50, 0.10], brand: dove, contents: body wash}
  - {id: bottle-3, category: bottle, position: [0.00, 0.50, 0.10], brand: dove, contents: body wash}
  - {id: can-1, category: can, position: [0.20, 0.50, 0.09], brand: gillette, contents: shaving foam}
  - {id: tube-1, category: tube, position: [-0.30, 0.25, 0.02], brand: colgate, state: lying flat}
  - {id: toothbrush-1, category: toothbrush, position: [-0.10, 0.25, 0.10], brand: oral-b, kind: electric}
  - {id: tin-1, category: tin, position: [0.10, 0.25, 0.02], brand: nivea, color: blue, size: little}
  - {id: box-1, category: box, position: [0.35, 0.25, 0.06], brand: kleenex}
