name: g6b-bathroom-shelf
batch: "grounding-r6b"
description: >
  A bathroom shelf holds a tube of Colgate toothpaste, a blue Oral-B electric
  toothbrush, a bottle of Cool Mint Listerine, a can of Gillette shaving foam,
  a disposable razor, a bar of Dove soap, a bottle of Head & Shoulders shampoo,
  a tube of Nivea hand cream, a box of Band-Aids, a bottle of Tylenol and a
  glass holding cotton swabs.
requests:
  - text: "My hands are so dry they're cracking."
    kind: need
    targets: [tube-2]
  - text: "Something minty, please."
    kind: property
    targets: [tube-1, bottle-1]
    why: The Listerine is Cool Mint and toothpaste is minty as a rule.
  - text: "Got anything I can shave with?"
    kind: use
    targets: [razor-1]
    why: The foam alone does not shave; the razor does.
  - text: "The tube that isn't toothpaste."
    kind: negation
    targets: [tube-2]
  - text: "Tylenol or Advil, whichever you can find."
    kind: alternative
    targets: [bottle-3]
    why: There is Tylenol but no Advil.
  - text: "Pass me some soap."
    kind: category
    targets: [soap-1]
  - text: "That blue one, is that mine? Hand it here."
    kind: reference
    targets: [toothbrush-1]
    why: The toothbrush is the only thing described as blue.
objects:
  - id: tube-1
    category: tube
    brand: colgate
    contents: toothpaste
    position: [-0.35, 0.10, 0.02]
  - id: toothbrush-1
    category: toothbrush
    brand: oral-b
    kind: electric
    color: blue
    position: [-0.28, 0.12, 0.10]
  - id: bottle-1
    category: bottle
    brand: listerine
    contents: mouthwash
    flavor: cool mint
    position: [-0.18, 0.12, 0.11]
  - id: can-1
    category: can
    brand: gillette
    contents: shaving foam
    position: [-0.08, 0.10, 0.09]
  - id: razor-1
    category: razor
    kind: disposable
    position: [0.00, 0.06, 0.01]
  - id: soap-1
    category: soap
    brand: dove
    kind: bar
    position: [0.08, 0.08, 0.02]
  - id: bottle-2
    category: bottle
    brand: head & shoulders
    contents: shampoo
    position: [0.16, 0.12, 0.11]
  - id: tube-2
    category: tube
    brand: nivea
    contents: hand cream
    position: [0.24, 0.08, 0.02]
  - id: box-1
    category: box
    brand: band-aid
    contents: bandages
    position: [0.31, 0.12, 0.04]
  - id: bottle-3
    category: bottle
    brand: tylenol
    contents: pills
    position: [0.38, 0.10, 0.05]
  - id: glass-1
    category: glass
    contents: cotton swabs
    position: [0.45, 0.12, 0.05]
