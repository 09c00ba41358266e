name: r5a-brands-bathroom
batch: "reading-r5a"
style: "brands"
description: >
  Little table next to the bath: a tube of Colgate, a Gillette razor, a bar of
  Dove, a big bottle of Head & Shoulders, the Listerine, my Oral-B electric
  toothbrush and a box of Kleenex.
requests:
  - text: the Colgate
    targets: [tube-1]
  - text: pass me a bottle
    targets: [bottle-1, bottle-2]
  - text: the Listerine
    targets: [bottle-2]
  - text: my Gillette
    targets: [razor-1]
  - text: a tissue, quick
    targets: [box-1]
  - text: the toothbrush
    targets: [toothbrush-1]
  - text: the shampoo
    targets: [bottle-1]
objects:
  - {id: tube-1, category: tube, position: [-0.25, 0.15, 0.015], brand: colgate}
  - {id: razor-1, category: razor, position: [-0.10, 0.15, 0.01], brand: gillette}
  - {id: soap-1, category: soap, position: [0.05, 0.15, 0.015], brand: dove}
  - {id: bottle-1, category: bottle, position: [-0.20, 0.40, 0.11], brand: "head & shoulders"}
  - {id: bottle-2, category: bottle, position: [0.00, 0.40, 0.10], brand: listerine}
  - {id: toothbrush-1, category: toothbrush, position: [0.20, 0.20, 0.02], brand: oral-b, kind: electric}
  - {id: box-1, category: box, position: [0.25, 0.45, 0.05], brand: kleenex}
