name: g8a-bathroom-shelf
batch: "grounding-r8a"
description: >
  A bathroom shelf holding a tube of Colgate mint toothpaste, a blue electric
  toothbrush, a green manual toothbrush, a bottle of Listerine Cool Mint
  mouthwash, a can of Gillette shaving foam, a disposable razor, a bottle of
  Head & Shoulders shampoo, a bar of Dove soap, a jar of cotton swabs, a
  hairbrush, and a bottle of ibuprofen.
requests:
  - text: My head is absolutely pounding.
    kind: need
    targets: [bottle-3]
  - text: Where's the Listerine? Hand it over.
    kind: brand
    targets: [bottle-1]
  - text: The toothbrush, not the electric one.
    kind: negation
    targets: [toothbrush-2]
  - text: I want something to clean my ears out with.
    kind: use
    targets: [jar-1]
  - text: Could you hand me the soap?
    kind: category
    targets: [soap-1]
  - text: something minty, but not the toothpaste
    kind: combined
    targets: [bottle-1]
  - text: the razor or the shaving foam, doesn't matter which
    kind: alternative
    targets: [razor-1, can-1]
  - text: The blue one that buzzes, pass it to me.
    kind: reference
    targets: [toothbrush-1]
objects:
  - {id: toothpaste-1, category: toothpaste, brand: colgate, flavor: mint, position: [-0.50, 0.10, 0.03]}
  - {id: toothbrush-1, category: toothbrush, kind: electric, color: blue, position: [-0.40, 0.12, 0.10]}
  - {id: toothbrush-2, category: toothbrush, kind: manual, color: green, position: [-0.33, 0.12, 0.09]}
  - {id: bottle-1, category: bottle, brand: listerine, contents: mouthwash, flavor: cool mint, position: [-0.20, 0.15, 0.12]}
  - {id: can-1, category: can, brand: gillette, contents: shaving foam, position: [-0.05, 0.14, 0.10]}
  - {id: razor-1, category: razor, kind: disposable, position: [0.05, 0.08, 0.01]}
  - {id: bottle-2, category: bottle, brand: head & shoulders, contents: shampoo, position: [0.15, 0.15, 0.12]}
  - {id: soap-1, category: soap, brand: dove, kind: bar, position: [0.26, 0.10, 0.02]}
  - {id: jar-1, category: jar, contents: cotton swabs, position: [0.36, 0.14, 0.06]}
  - {id: hairbrush-1, category: hairbrush, position: [0.46, 0.10, 0.02]}
  - {id: bottle-3, category: bottle, contents: ibuprofen, position: [0.56, 0.15, 0.05]}
