name: g14b-bathroom-shelf
batch: "grounding-r14b"
description: >
  A bathroom shelf with a tube of Colgate toothpaste, a blue toothbrush and a
  pink toothbrush, a bottle of Listerine mouthwash, a can of Gillette shaving
  foam, a disposable razor, a bar of soap, a Dove deodorant stick, a bottle of
  Head & Shoulders shampoo, a box of cotton swabs, and a small jar of Vaseline.
requests:
  - text: "My lips are so chapped they're cracking."
    kind: need
    targets: [jar-1]
  - text: "Where's the Listerine? Hand it here."
    kind: brand
    targets: [bottle-1]
  - text: "My toothbrush is the one that isn't pink."
    kind: negation
    targets: [toothbrush-1]
  - text: "I need something to clean my ears out."
    kind: use
    targets: [box-1]
  - text: "Can you pass me the soap?"
    kind: category
    targets: [soap-1]
  - text: "Anything up there that smells minty?"
    kind: property
    targets: [toothpaste-1, bottle-1]
    why: "Toothpaste and Listerine are typically mint-flavoured."
  - text: "Do we have a shampoo that isn't anti-dandruff?"
    kind: combined
    targets: []
    why: "The only shampoo is Head & Shoulders, which is an anti-dandruff shampoo."
  - text: "The razor or the shaving foam, either one."
    kind: alternative
    targets: [razor-1, can-1]
objects:
  - id: toothpaste-1
    category: toothpaste
    brand: colgate
    position: [-0.45, 0.10, 0.02]
  - id: toothbrush-1
    category: toothbrush
    color: blue
    position: [-0.36, 0.12, 0.01]
  - id: toothbrush-2
    category: toothbrush
    color: pink
    position: [-0.30, 0.13, 0.01]
  - id: bottle-1
    category: bottle
    brand: listerine
    contents: mouthwash
    position: [-0.20, 0.18, 0.11]
  - id: can-1
    category: can
    brand: gillette
    contents: shaving foam
    position: [-0.08, 0.18, 0.09]
  - id: razor-1
    category: razor
    kind: disposable
    position: [0.02, 0.10, 0.01]
  - id: soap-1
    category: soap
    position: [0.12, 0.12, 0.02]
  - id: deodorant-1
    category: deodorant
    brand: dove
    position: [0.22, 0.16, 0.06]
  - id: bottle-2
    category: bottle
    brand: head & shoulders
    contents: shampoo
    position: [0.32, 0.18, 0.11]
  - id: box-1
    category: box
    contents: cotton swabs
    position: [0.42, 0.14, 0.04]
  - id: jar-1
    category: jar
    brand: vaseline
    contents: petroleum jelly
    position: [0.50, 0.10, 0.02]
