name: g13a-bathroom-shelf
batch: "grounding-r13a"
description: >
  On the bathroom shelf: a tube of Colgate toothpaste, an Oral-B electric
  toothbrush, a blue manual toothbrush, a bottle of Listerine mouthwash, a
  tube of Nivea hand cream, a Gillette razor, a can of shaving foam, a box of
  Band-Aids, a glass jar of cotton swabs, a bottle of Head & Shoulders shampoo
  and a bar of soap sitting in a soap dish.
requests:
  - text: "Pass me the Listerine, would you?"
    kind: brand
    targets: [bottle-1]
  - text: "My hands are so dry they're starting to crack."
    kind: need
    targets: [tube-2]
  - text: "Anything minty up there?"
    kind: property
    targets: [tube-1, bottle-1]
  - text: "The toothbrush that doesn't need charging."
    kind: negation
    targets: [toothbrush-2]
  - text: "I want to clean out my ears — what've we got?"
    kind: use
    targets: [jar-1]
  - text: "Something in a tube, as long as it isn't toothpaste."
    kind: combined
    targets: [tube-2]
  - text: "I nicked myself with that thing this morning. Hand it over so I can rinse the blade."
    kind: reference
    targets: [razor-1]
    why: "the only thing on the shelf with a blade is the razor"
  - text: "Soap or body wash, whatever you can reach."
    kind: alternative
    targets: [soap-1]
objects:
  - id: tube-1
    category: tube
    brand: colgate
    contents: toothpaste
    position: [-0.4, 0.1, 0.02]
  - id: toothbrush-1
    category: toothbrush
    brand: oral-b
    kind: electric
    position: [-0.3, 0.12, 0.1]
  - id: toothbrush-2
    category: toothbrush
    kind: manual
    color: blue
    position: [-0.24, 0.1, 0.01]
  - id: bottle-1
    category: bottle
    brand: listerine
    contents: mouthwash
    position: [-0.12, 0.15, 0.1]
  - id: tube-2
    category: tube
    brand: nivea
    contents: hand cream
    position: [0.0, 0.1, 0.02]
  - id: razor-1
    category: razor
    brand: gillette
    position: [0.1, 0.08, 0.01]
  - id: can-1
    category: can
    contents: shaving foam
    position: [0.18, 0.15, 0.09]
  - id: box-1
    category: box
    brand: band-aid
    contents: bandages
    position: [0.28, 0.12, 0.03]
  - id: jar-1
    category: jar
    material: glass
    contents: cotton swabs
    position: [0.36, 0.14, 0.05]
  - id: bottle-2
    category: bottle
    brand: head & shoulders
    contents: shampoo
    position: [0.46, 0.15, 0.11]
  - id: dish-1
    category: soap dish
    position: [0.56, 0.12, 0.01]
  - id: soap-1
    category: soap
    position: [0.56, 0.12, 0.03]
    in: dish-1
