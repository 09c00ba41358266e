name: r10b-brands-bathroom
batch: "reading-r10b"
style: "brands"
description: >
  Bathroom shelf by the mirror. Left to right: tube of Colgate, an Oral-B
  electric toothbrush on its charger, a Gillette razor, a blue tin of Nivea,
  a bar of Dove still in the box. Along the back are a bottle of Head &
  Shoulders, the Listerine, a box of Q-tips and the Johnson's baby powder.
requests:
  - text: the Colgate
    targets: [tube-1]
  - text: pass me the Nivea
    targets: [tin-1]
  - text: mouthwash please
    targets: [bottle-2]
  - text: the Dove
    targets: [soap-1]
  - text: my toothbrush
    targets: [toothbrush-1]
  - text: I need shampoo
    targets: [bottle-1]
  - text: a cotton bud
    targets: [box-1]
objects:
  - id: tube-1
    category: tube
    position: [-0.4, 0.2, 0.015]
    brand: colgate
    contents: toothpaste
  - id: charger-1
    category: charger
    position: [-0.2, 0.2, 0.015]
  - id: toothbrush-1
    category: toothbrush
    position: [-0.2, 0.2, 0.12]
    rests_on: charger-1
    brand: oral-b
    kind: electric
  - id: razor-1
    category: razor
    position: [0.0, 0.2, 0.01]
    brand: gillette
  - id: tin-1
    category: tin
    position: [0.2, 0.2, 0.02]
    brand: nivea
    color: blue
  - id: soap-1
    category: soap
    position: [0.4, 0.2, 0.02]
    brand: dove
    state: in the box
  - id: bottle-1
    category: bottle
    position: [-0.3, 0.5, 0.1]
    brand: head & shoulders
    contents: shampoo
  - id: bottle-2
    category: bottle
    position: [-0.1, 0.5, 0.1]
    brand: listerine
    contents: mouthwash
  - id: box-1
    category: box
    position: [0.1, 0.5, 0.05]
    brand: q-tips
    contents: cotton buds
  - id: bottle-3
    category: bottle
    position: [0.3, 0.5, 0.09]
    brand: johnson's
    contents: baby powder
