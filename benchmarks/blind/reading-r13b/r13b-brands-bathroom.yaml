name: r13b-brands-bathroom
batch: "reading-r13b"
style: "brands"
description: >
  On the shelf over the sink: a tube of Colgate, Sam's Oral-B electric
  toothbrush, a bottle of Head & Shoulders, a can of Gillette shaving gel, one of
  those blue Nivea tins, two bars of Dove still in their wrappers, and a box of
  Kleenex at the end.
requests:
  - text: the toothpaste
    targets: [tube-1]
  - text: pass me the Nivea
    targets: [tin-1]
  - text: a bar of soap
    targets: [soap-1, soap-2]
  - text: the shampoo
    targets: [bottle-1]
  - text: a tissue please
    targets: [box-1]
  - text: the shaving gel
    targets: [can-1]
  - text: Sam's toothbrush
    targets: [brush-1]
objects:
  - id: tube-1
    category: tube
    position: [-0.40, 0.15, 0.02]
    brand: colgate
  - id: brush-1
    category: toothbrush
    position: [-0.28, 0.15, 0.10]
    brand: oral-b
    kind: electric
    owner: sam
  - id: bottle-1
    category: bottle
    position: [-0.15, 0.15, 0.10]
    brand: "head & shoulders"
  - id: can-1
    category: can
    position: [-0.02, 0.15, 0.09]
    brand: gillette
    contents: shaving gel
  - id: tin-1
    category: tin
    position: [0.10, 0.15, 0.02]
    brand: nivea
    color: blue
  - id: soap-1
    category: soap
    position: [0.20, 0.15, 0.02]
    brand: dove
    shape: bar
    state: wrapped
  - id: soap-2
    category: soap
    position: [0.28, 0.15, 0.02]
    brand: dove
    shape: bar
    state: wrapped
  - id: box-1
    category: box
    position: [0.45, 0.15, 0.05]
    brand: kleenex
