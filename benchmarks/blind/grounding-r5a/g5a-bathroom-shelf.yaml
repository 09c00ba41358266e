name: g5a-bathroom-shelf
batch: "grounding-r5a"
description: >
  On the bathroom shelf: a tube of Colgate toothpaste, an Oral-B electric
  toothbrush, an empty blue plastic cup, a bottle of Listerine mouthwash, a
  bottle of Head & Shoulders shampoo, a bar of Dove soap, a Gillette razor, a
  can of shaving cream, a small jar of cotton swabs, a pair of nail clippers,
  a pink hairbrush, and an Old Spice deodorant stick.
requests:
  - text: "My breath is awful after all that garlic."
    kind: need
    targets: [bottle-1, toothpaste-1, toothbrush-1]
    why: Mouthwash fixes it fastest, but brushing with the toothpaste and toothbrush would be accepted too.
  - text: "Can you pass the Head and Shoulders?"
    kind: brand
    targets: [bottle-2]
  - text: "Careful, is there anything sharp up there? Hand it down."
    kind: property
    targets: [razor-1, clippers-1]
  - text: "I want something to clean my ears out with."
    kind: use
    targets: [jar-1]
  - text: "One of the bottles, but not the shampoo."
    kind: negation
    targets: [bottle-1]
  - text: "Give me that blue thing, I want to rinse it out."
    kind: reference
    targets: [cup-1]
  - text: "The Dove or the Old Spice, either one."
    kind: alternative
    targets: [soap-1, deodorant-1]
  - text: "Do we have a toothbrush that isn't electric?"
    kind: combined
    targets: []
    why: The only toothbrush on the shelf is the electric Oral-B.
objects:
  - id: toothpaste-1
    category: toothpaste
    brand: colgate
    position: [-0.50, 0.10, 0.02]
  - id: toothbrush-1
    category: electric toothbrush
    brand: oral-b
    position: [-0.42, 0.12, 0.10]
  - id: cup-1
    category: cup
    color: blue
    material: plastic
    state: empty
    position: [-0.34, 0.12, 0.05]
  - id: bottle-1
    category: bottle
    brand: listerine
    contents: mouthwash
    position: [-0.24, 0.12, 0.10]
  - id: bottle-2
    category: bottle
    brand: head & shoulders
    contents: shampoo
    position: [-0.14, 0.12, 0.11]
  - id: soap-1
    category: soap
    brand: dove
    kind: bar
    position: [-0.04, 0.10, 0.02]
  - id: razor-1
    category: razor
    brand: gillette
    position: [0.05, 0.08, 0.01]
  - id: can-1
    category: can
    contents: shaving cream
    position: [0.14, 0.12, 0.09]
  - id: jar-1
    category: jar
    contents: cotton swabs
    position: [0.23, 0.12, 0.04]
  - id: clippers-1
    category: nail clippers
    position: [0.30, 0.08, 0.01]
  - id: brush-1
    category: hairbrush
    color: pink
    position: [0.40, 0.10, 0.02]
  - id: deodorant-1
    category: deodorant
    brand: old spice
    kind: stick
    position: [0.50, 0.12, 0.06]
