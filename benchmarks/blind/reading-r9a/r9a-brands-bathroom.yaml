name: r9a-brands-bathroom
batch: "reading-r9a"
style: "brands"
description: >
  By the sink: a tube of Colgate, nearly squeezed out, and a new tube of Sensodyne still in its box. A
  Gillette razor, a can of Nivea shaving foam, and a bottle of Listerine, the blue one. Two rolls of
  Andrex on the back corner, one on top of the other.
requests:
  - text: the Colgate
    targets: [tube-1]
  - text: toothpaste
    targets: [tube-1, tube-2]
  - text: the mouthwash
    targets: [bottle-1]
  - text: the top toilet roll
    targets: [roll-2]
  - text: the Gillette
    targets: [razor-1]
  - text: the box
    targets: [box-1]
objects:
  - id: tube-1
    category: tube
    position: [-0.30, 0.20, 0.02]
    brand: colgate
    contents: toothpaste
    state: nearly empty
  - id: box-1
    category: box
    position: [-0.15, 0.20, 0.02]
  - id: tube-2
    category: tube
    position: [-0.15, 0.20, 0.02]
    in: box-1
    brand: sensodyne
    contents: toothpaste
    state: new
  - id: razor-1
    category: razor
    position: [0.0, 0.15, 0.01]
    brand: gillette
  - id: can-1
    category: can
    position: [0.15, 0.25, 0.09]
    brand: nivea
    contents: shaving foam
  - id: bottle-1
    category: bottle
    position: [0.30, 0.25, 0.10]
    brand: listerine
    color: blue
  - id: roll-1
    category: toilet roll
    position: [0.45, 0.50, 0.05]
    brand: andrex
  - id: roll-2
    category: toilet roll
    position: [0.45, 0.50, 0.15]
    rests_on: roll-1
    brand: andrex
