name: r12b-brands-bathroom
batch: "reading-r12b"
style: "brands"
description: >
  Bathroom counter: a tube of Colgate, squeezed flat in the middle; an Oral-B
  electric toothbrush standing on its charger; a can of Gillette shaving foam; a
  bottle of Head & Shoulders; a bar of Dove soap; a box of Kleenex; and two
  bottles of Nivea, one body lotion and one sunscreen.
requests:
  - text: the toothpaste
    targets: [tube-1]
  - text: grab the Nivea
    targets: [bottle-2, bottle-3]
  - text: the sunscreen
    targets: [bottle-3]
  - text: can I have a tissue
    targets: [box-1]
  - text: the shampoo
    targets: [bottle-1]
  - text: pass me the Oral-B
    targets: [toothbrush-1]
objects:
  - id: tube-1
    category: tube
    position: [-0.3, 0.2, 0.015]
    brand: colgate
    state: squeezed flat in the middle
  - id: charger-1
    category: charger
    position: [-0.1, 0.45, 0.02]
  - id: toothbrush-1
    category: toothbrush
    position: [-0.1, 0.45, 0.13]
    rests_on: charger-1
    brand: oral-b
    kind: electric
  - id: can-1
    category: can
    position: [0.1, 0.5, 0.09]
    brand: gillette
    contents: shaving foam
  - id: bottle-1
    category: bottle
    position: [0.25, 0.5, 0.1]
    brand: "head & shoulders"
  - id: soap-1
    category: soap
    position: [-0.4, 0.4, 0.015]
    brand: dove
    kind: bar
  - id: box-1
    category: box
    position: [0.45, 0.35, 0.06]
    brand: kleenex
  - id: bottle-2
    category: bottle
    position: [0.35, 0.6, 0.09]
    brand: nivea
    contents: body lotion
  - id: bottle-3
    category: bottle
    position: [0.45, 0.62, 0.08]
    brand: nivea
    contents: sunscreen
