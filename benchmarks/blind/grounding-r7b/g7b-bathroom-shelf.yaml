name: g7b-bathroom-shelf
batch: "grounding-r7b"
description: >
  A bathroom shelf holds a tube of Colgate toothpaste, a blue toothbrush and a
  pink toothbrush, a bottle of Head & Shoulders shampoo, a bottle of Listerine
  mouthwash, a Gillette razor, an Old Spice deodorant, a glass jar of cotton
  balls, a tube of Nivea hand cream, a black comb and a bottle of Advil.
requests:
  - text: "Grab my Advil off the shelf, will you?"
    kind: brand
    targets: [bottle-3]
  - text: "Anything minty up there?"
    kind: property
    targets: [toothpaste-1, bottle-2]
    why: "Toothpaste and mouthwash are the minty things."
  - text: "My hands are so dry they're cracking."
    kind: need
    targets: [tube-1]
  - text: "My toothbrush, the one that isn't pink."
    kind: negation
    targets: [toothbrush-1]
  - text: "Those cotton balls, just bring the whole jar."
    kind: reference
    targets: [jar-1]
  - text: "Listerine or Colgate, either one's fine."
    kind: alternative
    targets: [bottle-2, toothpaste-1]
  - text: "Something I can wash my hair with."
    kind: use
    targets: [bottle-1]
  - text: "A bottle of something for my mouth, not the stuff for hair."
    kind: combined
    targets: [bottle-2]
    why: "The Listerine is the bottled mouth product; the toothpaste is a tube and the Advil is pills."
objects:
  - id: toothpaste-1
    category: toothpaste
    brand: colgate
    position: [-0.45, 0.10, 0.02]
  - id: toothbrush-1
    category: toothbrush
    color: blue
    position: [-0.35, 0.10, 0.01]
  - id: toothbrush-2
    category: toothbrush
    color: pink
    position: [-0.30, 0.11, 0.01]
  - id: bottle-1
    category: bottle
    brand: "head & shoulders"
    contents: shampoo
    position: [-0.18, 0.12, 0.10]
  - id: bottle-2
    category: bottle
    brand: listerine
    contents: mouthwash
    position: [-0.08, 0.12, 0.11]
  - id: razor-1
    category: razor
    brand: gillette
    position: [0.02, 0.08, 0.01]
  - id: deodorant-1
    category: deodorant
    brand: old spice
    position: [0.12, 0.12, 0.06]
  - id: jar-1
    category: jar
    contents: cotton balls
    material: glass
    position: [0.22, 0.12, 0.06]
  - id: tube-1
    category: tube
    brand: nivea
    contents: hand cream
    position: [0.32, 0.10, 0.02]
  - id: comb-1
    category: comb
    color: black
    position: [0.40, 0.08, 0.005]
  - id: bottle-3
    category: bottle
    brand: advil
    contents: ibuprofen
    position: [0.48, 0.12, 0.05]
