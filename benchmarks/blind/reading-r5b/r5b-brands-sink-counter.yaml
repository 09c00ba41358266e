name: r5b-brands-sink-counter
batch: "reading-r5b"
style: "brands"
description: >
  By the sink there's a tube of Colgate, squeezed from the middle as usual, a
  Gillette razor, a bottle of Head & Shoulders, the blue tin of Nivea, a box of
  Kleenex and two Q-tips just lying loose next to it.
requests:
  - text: the toothpaste
    targets: [tube-1]
  - text: shampoo
    targets: [bottle-1]
  - text: a Q-tip
    targets: [swab-1, swab-2]
  - text: the Nivea
    targets: [tin-1]
  - text: can I get a tissue
    targets: [box-1]
  - text: the razor
    targets: [razor-1]
objects:
  - {id: tube-1, category: tube, position: [-0.30, 0.20, 0.02], brand: colgate, state: squeezed from the middle}
  - {id: razor-1, category: razor, position: [-0.15, 0.15, 0.01], brand: gillette}
  - {id: bottle-1, category: bottle, position: [0.00, 0.40, 0.10], brand: "head & shoulders"}
  - {id: tin-1, category: tin, position: [0.15, 0.30, 0.02], brand: nivea, color: blue}
  - {id: box-1, category: box, position: [0.35, 0.35, 0.06], brand: kleenex}
  - {id: swab-1, category: cotton swab, position: [0.30, 0.18, 0.005], brand: q-tips}
  - {id: swab-2, category: cotton swab, position: [0.33, 0.17, 0.005], brand: q-tips}
