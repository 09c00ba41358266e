name: r9b-typos-garden
batch: "reading-r9b"
style: "typos"
description: >
  On teh garden table thers a watering can (blue), a pair of glvoes, two flower pots one
  brokne, and a bag of bird seed. Also my sunglases and a glas of lemonaid.
requests:
  - text: the broken pot
    targets: [pot-1]
  - text: a flower pot
    targets: [pot-1, pot-2]
  - text: my sunglasses
    targets: [sunglasses-1]
  - text: the lemonade
    targets: [glass-1]
  - text: the bird seed
    targets: [bag-1]
objects:
  - {id: can-1, category: watering can, color: blue, position: [-0.35, 0.4, 0.12]}
  - {id: gloves-1, category: gloves, position: [-0.1, 0.2, 0.01]}
  - {id: pot-1, category: flower pot, state: broken, position: [0.15, 0.45, 0.05]}
  - {id: pot-2, category: flower pot, position: [0.3, 0.45, 0.05]}
  - {id: bag-1, category: bag, contents: bird seed, position: [0.35, 0.2, 0.06]}
  - {id: sunglasses-1, category: sunglasses, position: [0.0, 0.1, 0.01]}
  - {id: glass-1, category: glass, contents: lemonade, position: [-0.25, 0.1, 0.06]}
