name: g12a-bathroom-shelf
batch: "grounding-r12a"
description: >
  A bathroom shelf holding a tube of Colgate toothpaste, a blue toothbrush and
  a pink toothbrush standing in a plastic cup, a green bottle of Listerine
  mouthwash, a Gillette razor, a can of Barbasol shaving cream, a container of
  dental floss, a glass jar of cotton swabs, a bottle of Nivea hand lotion, a
  Dove deodorant stick and a box of Kleenex.
requests:
  - text: "ugh, my breath still smells of garlic"
    kind: need
    targets: [mouthwash-1, toothpaste-1, floss-1]
    why: Mouthwash, toothpaste or floss would all help with bad breath.
  - text: "could you pass the Listerine?"
    kind: brand
    targets: [mouthwash-1]
  - text: "the toothbrush that's not the pink one"
    kind: negation
    targets: [toothbrush-1]
  - text: "careful, I'm after something sharp up there"
    kind: property
    targets: [razor-1]
  - text: "something to clean my ears out with"
    kind: use
    targets: [swabs-1]
  - text: "what the toothbrushes are standing in, hand it over, it needs a rinse"
    kind: reference
    targets: [cup-1]
  - text: "floss or mouthwash, either one"
    kind: alternative
    targets: [floss-1, mouthwash-1]
  - text: "is there any sunscreen on the shelf?"
    kind: category
    targets: []
    why: Lotion and shaving cream are there, but nothing is sunscreen.
objects:
  - id: toothpaste-1
    category: toothpaste
    brand: colgate
    position: [-0.40, 0.10, 0.02]
  - id: cup-1
    category: cup
    material: plastic
    position: [-0.25, 0.12, 0.05]
  - id: toothbrush-1
    category: toothbrush
    color: blue
    in: cup-1
    position: [-0.26, 0.12, 0.10]
  - id: toothbrush-2
    category: toothbrush
    color: pink
    in: cup-1
    position: [-0.24, 0.12, 0.10]
  - id: mouthwash-1
    category: bottle
    brand: listerine
    contents: mouthwash
    color: green
    position: [-0.10, 0.12, 0.10]
  - id: razor-1
    category: razor
    brand: gillette
    position: [0.02, 0.08, 0.01]
  - id: shaving-cream-1
    category: can
    brand: barbasol
    contents: shaving cream
    position: [0.12, 0.12, 0.09]
  - id: floss-1
    category: dental floss
    position: [0.22, 0.08, 0.015]
  - id: swabs-1
    category: jar
    contents: cotton swabs
    material: glass
    position: [0.30, 0.12, 0.05]
  - id: lotion-1
    category: bottle
    brand: nivea
    contents: hand lotion
    position: [0.40, 0.12, 0.08]
  - id: deodorant-1
    category: deodorant
    brand: dove
    kind: stick
    position: [0.48, 0.10, 0.06]
  - id: tissues-1
    category: tissue box
    brand: kleenex
    position: [0.60, 0.12, 0.06]
