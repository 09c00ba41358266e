name: r14a-brands-bathroom-shelf
batch: "reading-r14a"
style: "brands"
description: >
  By the bathroom sink: a tube of Colgate lying on its side, an Oral-B
  electric toothbrush on its charger, and a bar of Dove soap. Further back,
  a bottle of Head & Shoulders shampoo and a can of Gillette shaving foam.
  There's a box of Kleenex at the end, a little blue tin of Nivea, and a
  pump bottle of Dettol handwash right next to the tap.
requests:
  - text: the toothpaste
    targets: [tube-1]
  - text: the shampoo
    targets: [bottle-1]
  - text: pass me the Nivea
    targets: [tin-1]
  - text: a tissue
    targets: [box-1]
  - text: the toothbrush
    targets: [toothbrush-1]
  - text: a bottle
    targets: [bottle-1, bottle-2]
objects:
  - id: tube-1
    category: tube
    position: [-0.20, 0.15, 0.015]
    brand: colgate
    state: on its side
  - id: toothbrush-1
    category: toothbrush
    position: [-0.35, 0.18, 0.10]
    brand: oral-b
    kind: electric
  - id: soap-1
    category: soap
    position: [-0.05, 0.15, 0.015]
    brand: dove
    kind: bar
  - id: bottle-1
    category: bottle
    position: [-0.25, 0.40, 0.10]
    brand: "head & shoulders"
    contents: shampoo
  - id: can-1
    category: can
    position: [-0.10, 0.42, 0.09]
    brand: gillette
    contents: shaving foam
  - id: box-1
    category: box
    position: [0.45, 0.30, 0.06]
    brand: kleenex
  - id: tin-1
    category: tin
    position: [0.25, 0.20, 0.015]
    brand: nivea
    color: blue
    size: little
  - id: bottle-2
    category: bottle
    position: [0.05, 0.40, 0.09]
    brand: dettol
    kind: pump
    contents: handwash
