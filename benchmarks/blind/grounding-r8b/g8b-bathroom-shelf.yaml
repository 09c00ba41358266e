name: g8b-bathroom-shelf
batch: "grounding-r8b"
description: >
  A bathroom shelf holding a tube of Colgate toothpaste, a white plastic cup
  with a blue manual toothbrush and a pink electric toothbrush standing in it,
  a bottle of Head & Shoulders shampoo, a bottle of Listerine mouthwash, a
  Gillette razor and a can of Gillette shaving cream, a Dove deodorant stick,
  a box of Q-tips, a bottle of Advil and a bottle of Nivea hand lotion.
requests:
  - text: "My head is absolutely pounding."
    kind: need
    targets: [bottle-3]
  - text: "Could you pass me the Gillette?"
    kind: brand
    targets: [razor-1, can-1]
    why: Both the razor and the shaving cream are Gillette.
  - text: "Something to freshen my breath with before the meeting."
    kind: use
    targets: [bottle-2, toothpaste-1]
  - text: "The toothbrush that isn't electric."
    kind: negation
    targets: [toothbrush-1]
  - text: "Anything moisturizing up there?"
    kind: property
    targets: [bottle-4]
  - text: "Either the shampoo or the mouthwash, I want to read the label."
    kind: alternative
    targets: [bottle-1, bottle-2]
  - text: "The cup those toothbrushes are standing in, it's getting grimy."
    kind: reference
    targets: [cup-1]
  - text: "One of the bottles, but not the shampoo and not the pills."
    kind: combined
    targets: [bottle-2, bottle-4]
    why: The other bottles are the mouthwash and the lotion.
objects:
  - id: toothpaste-1
    category: toothpaste
    brand: colgate
    position: [-0.30, 0.10, 0.02]
  - id: cup-1
    category: cup
    material: plastic
    color: white
    position: [-0.20, 0.12, 0.05]
  - id: toothbrush-1
    category: toothbrush
    color: blue
    kind: manual
    position: [-0.21, 0.12, 0.10]
    in: cup-1
  - id: toothbrush-2
    category: toothbrush
    color: pink
    kind: electric
    position: [-0.19, 0.12, 0.11]
    in: cup-1
  - id: bottle-1
    category: bottle
    brand: head & shoulders
    contents: shampoo
    position: [-0.05, 0.14, 0.10]
  - id: bottle-2
    category: bottle
    brand: listerine
    contents: mouthwash
    position: [0.05, 0.14, 0.11]
  - id: razor-1
    category: razor
    brand: gillette
    position: [0.15, 0.08, 0.01]
  - id: can-1
    category: can
    brand: gillette
    contents: shaving cream
    position: [0.22, 0.12, 0.09]
  - id: deodorant-1
    category: deodorant
    brand: dove
    position: [0.30, 0.12, 0.06]
  - id: box-1
    category: box
    brand: q-tips
    contents: cotton swabs
    position: [0.38, 0.10, 0.04]
  - id: bottle-3
    category: bottle
    brand: advil
    contents: ibuprofen
    position: [0.45, 0.12, 0.05]
  - id: bottle-4
    category: bottle
    brand: nivea
    contents: hand lotion
    position: [0.53, 0.12, 0.09]
