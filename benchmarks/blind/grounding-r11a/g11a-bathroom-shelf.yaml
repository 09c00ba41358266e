name: g11a-bathroom-shelf
batch: "grounding-r11a"
description: >
  A bathroom shelf with a tube of Colgate toothpaste, a glass cup holding a
  blue toothbrush and a pink toothbrush, a bottle of Head & Shoulders shampoo,
  a bar of soap, a can of Gillette shaving foam, a disposable razor, a bottle
  of Listerine, a box of cotton swabs, a hairbrush, and a jar of Nivea cream.
requests:
  - text: "My hair is a tangled mess this morning."
    kind: need
    targets: [hairbrush-1]
  - text: "Pass me my toothbrush. Not the pink one, that's my sister's."
    kind: negation
    targets: [toothbrush-1]
  - text: "Could you reach the Listerine for me?"
    kind: brand
    targets: [bottle-2]
  - text: "What can I clean my ears out with?"
    kind: use
    targets: [box-1]
  - text: "Is there anything minty up there?"
    kind: property
    targets: [toothpaste-1, bottle-2]
    why: Toothpaste and Listerine are the minty things; nothing else on the shelf is.
  - text: "Is there some kind of moisturizer up there?"
    kind: category
    targets: [jar-1]
  - text: "I need to shave. The blade, not the foam."
    kind: combined
    targets: [razor-1]
  - text: "The thing both toothbrushes are standing in is grimy. Can you get it down for me?"
    kind: reference
    targets: [cup-1]
objects:
  - id: toothpaste-1
    category: toothpaste
    brand: "colgate"
    position: [-0.40, 0.12, 0.02]
  - id: cup-1
    category: cup
    material: "glass"
    position: [-0.30, 0.15, 0.05]
  - id: toothbrush-1
    category: toothbrush
    color: "blue"
    in: cup-1
    position: [-0.31, 0.15, 0.10]
  - id: toothbrush-2
    category: toothbrush
    color: "pink"
    in: cup-1
    position: [-0.29, 0.15, 0.10]
  - id: bottle-1
    category: bottle
    brand: "head & shoulders"
    contents: "shampoo"
    position: [-0.15, 0.15, 0.10]
  - id: soap-1
    category: soap
    position: [-0.05, 0.12, 0.02]
  - id: can-1
    category: can
    brand: "gillette"
    contents: "shaving foam"
    position: [0.05, 0.15, 0.09]
  - id: razor-1
    category: razor
    kind: "disposable"
    position: [0.12, 0.10, 0.01]
  - id: bottle-2
    category: bottle
    brand: "listerine"
    contents: "mouthwash"
    position: [0.22, 0.15, 0.11]
  - id: box-1
    category: box
    contents: "cotton swabs"
    position: [0.32, 0.14, 0.04]
  - id: hairbrush-1
    category: hairbrush
    position: [0.42, 0.12, 0.02]
  - id: jar-1
    category: jar
    brand: "nivea"
    contents: "cream"
    position: [0.52, 0.15, 0.03]
