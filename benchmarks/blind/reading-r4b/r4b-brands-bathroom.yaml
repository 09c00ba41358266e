name: r4b-brands-bathroom
batch: "reading-r4b"
style: "brands"
description: >
  By the sink: a tube of Colgate squeezed almost flat, an Oral-B electric toothbrush
  standing on its charger, a can of Gillette shaving gel, Nivea cream in the little
  blue tin, a bottle of Head & Shoulders, a pack of Kleenex and two bars of Dove,
  one of them still in its wrapper.
requests:
  - text: the toothpaste
    targets: [tube-1]
  - text: the Oral-B
    targets: [toothbrush-1]
  - text: the Nivea
    targets: [tin-1]
  - text: the Dove that's already unwrapped
    targets: [soap-2]
  - text: a bar of soap
    targets: [soap-1, soap-2]
  - text: shampoo
    targets: [bottle-1]
  - text: a tissue
    targets: [pack-1]
objects:
  - {id: tube-1, category: tube, brand: colgate, state: squeezed flat, position: [-0.30, 0.25, 0.015]}
  - {id: charger-1, category: charger, position: [-0.10, 0.55, 0.02]}
  - {id: toothbrush-1, category: toothbrush, brand: oral-b, kind: electric, rests_on: charger-1, position: [-0.10, 0.55, 0.14]}
  - {id: can-1, category: can, brand: gillette, contents: shaving gel, position: [0.10, 0.60, 0.09]}
  - {id: tin-1, category: tin, brand: nivea, color: blue, size: little, contents: cream, position: [0.20, 0.30, 0.02]}
  - {id: bottle-1, category: bottle, brand: head & shoulders, position: [0.35, 0.60, 0.11]}
  - {id: pack-1, category: pack, brand: kleenex, position: [0.45, 0.30, 0.03]}
  - {id: soap-1, category: soap, brand: dove, state: wrapped, position: [-0.45, 0.40, 0.02]}
  - {id: soap-2, category: soap, brand: dove, position: [-0.40, 0.30, 0.02]}
