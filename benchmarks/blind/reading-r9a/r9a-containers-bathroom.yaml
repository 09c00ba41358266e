name: r9a-containers-bathroom
batch: "reading-r9a"
style: "containers"
description: >
  There's a wash bag on the shelf by the sink, unzipped, with a razor and a small tube of toothpaste
  inside, and inside that a little zip pouch with a pair of earrings. A glass beside it holds cotton
  buds. There's also a tin of plasters with the lid on.
requests:
  - text: the earrings
    targets: [earring-1, earring-2]
  - text: the toothpaste
    targets: [tube-1]
  - text: the pouch
    targets: [pouch-1]
  - text: the plasters
    targets: [tin-1]
  - text: the glass of cotton buds
    targets: [glass-1]
  - text: the nail scissors
    targets: []
objects:
  - id: bag-1
    category: wash bag
    position: [0.0, 0.25, 0.06]
    state: unzipped
  - id: razor-1
    category: razor
    position: [-0.03, 0.25, 0.04]
    in: bag-1
  - id: tube-1
    category: tube
    position: [0.02, 0.25, 0.04]
    in: bag-1
    contents: toothpaste
    size: small
  - id: pouch-1
    category: zip pouch
    position: [0.0, 0.27, 0.05]
    in: bag-1
    size: little
  - id: earring-1
    category: earring
    position: [-0.005, 0.27, 0.05]
    in: pouch-1
  - id: earring-2
    category: earring
    position: [0.005, 0.27, 0.05]
    in: pouch-1
  - id: glass-1
    category: glass
    position: [0.20, 0.25, 0.05]
    contents: cotton buds
  - id: tin-1
    category: tin
    position: [-0.20, 0.20, 0.02]
    contents: plasters
    state: lid on
