name: g9a-bathroom-shelf
batch: "grounding-r9a"
description: >
  A bathroom shelf with a bottle of Advil, a tube of Colgate toothpaste, a
  green toothbrush, a can of Gillette shaving foam, a disposable razor, a
  bottle of Head & Shoulders shampoo, a bar of soap, a stick of deodorant, a
  small cup of cotton swabs, and a glass of water.
requests:
  - text: some toiletries, whatever's handy
    kind: category
    targets: [toothpaste-1, toothbrush-1, foam-1, razor-1, shampoo-1, soap-1, deodorant-1, cup-1, swab-1]
    why: everything on the shelf except the painkillers and the water glass is a toiletry
  - text: my head is pounding
    kind: need
    targets: [bottle-1]
  - text: can I have the Head and Shoulders
    kind: brand
    targets: [shampoo-1]
  - text: something to wash my hands with, not the shampoo
    kind: negation
    targets: [soap-1]
  - text: the cup with the Q-tips in it
    kind: reference
    targets: [cup-1]
  - text: I've got something stuck in my ear
    kind: use
    targets: [swab-1, cup-1]
    why: a cotton swab; handing over the cup of swabs also works
  - text: anything with a blade
    kind: property
    targets: [razor-1]
objects:
  - {id: bottle-1, category: pill bottle, brand: advil, contents: ibuprofen, position: [-0.40, 0.10, 0.06]}
  - {id: toothpaste-1, category: toothpaste, brand: colgate, position: [-0.30, 0.12, 0.02]}
  - {id: toothbrush-1, category: toothbrush, color: green, position: [-0.20, 0.10, 0.01]}
  - {id: foam-1, category: shaving foam, brand: gillette, position: [-0.10, 0.12, 0.09]}
  - {id: razor-1, category: razor, kind: disposable, position: [0.00, 0.08, 0.01]}
  - {id: shampoo-1, category: shampoo, brand: head & shoulders, position: [0.10, 0.12, 0.11]}
  - {id: soap-1, category: soap, kind: bar, position: [0.20, 0.10, 0.02]}
  - {id: deodorant-1, category: deodorant, kind: stick, position: [0.28, 0.12, 0.06]}
  - {id: cup-1, category: cup, contents: cotton swabs, position: [0.36, 0.10, 0.05]}
  - {id: swab-1, category: cotton swab, in: cup-1, position: [0.36, 0.10, 0.08]}
  - {id: glass-1, category: glass, contents: water, position: [0.45, 0.10, 0.06]}
