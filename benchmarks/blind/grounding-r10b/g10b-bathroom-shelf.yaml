name: g10b-bathroom-shelf
batch: "grounding-r10b"
description: >
  A bathroom shelf holding a tube of Colgate toothpaste, a blue toothbrush and
  a pink toothbrush standing in a plastic cup, a bottle of Listerine
  mouthwash, a bottle of Head & Shoulders shampoo, a bottle of Nivea lotion, a
  Gillette razor, a jar of cotton balls, a pack of Oral-B floss and a Dove
  deodorant stick.
requests:
  - text: "My breath is terrible and I've got a meeting in ten minutes."
    kind: need
    targets: [mouthwash-1, toothpaste-1, toothbrush-1, toothbrush-2]
    why: mouthwash, toothpaste or a toothbrush would all help.
  - text: "Can you reach the Listerine for me?"
    kind: brand
    targets: [mouthwash-1]
  - text: "Grab me a toothbrush — not the pink one, that's hers."
    kind: negation
    targets: [toothbrush-1]
  - text: "Something to get food out from between my teeth."
    kind: use
    targets: [floss-1, toothbrush-1, toothbrush-2]
    why: floss is best, but a toothbrush would also do.
  - text: "Hand me whatever's sharp up there, I don't want the kids getting at it."
    kind: property
    targets: [razor-1]
  - text: "Shampoo or conditioner, whichever you can find."
    kind: alternative
    targets: [shampoo-1]
    why: there is no conditioner, so only the shampoo fits.
  - text: "The cup those brushes are standing in — can I have it to rinse?"
    kind: reference
    targets: [cup-1]
  - text: "A bottle that isn't for my hair or my mouth."
    kind: combined
    targets: [lotion-1]
    why: the bottles are mouthwash, shampoo and lotion; only the lotion is left.
objects:
  - id: toothpaste-1
    category: toothpaste
    brand: colgate
    position: [-0.30, 0.10, 0.02]
  - id: cup-1
    category: cup
    material: plastic
    position: [-0.15, 0.12, 0.05]
  - id: toothbrush-1
    category: toothbrush
    color: blue
    position: [-0.16, 0.12, 0.09]
    in: cup-1
  - id: toothbrush-2
    category: toothbrush
    color: pink
    position: [-0.14, 0.12, 0.09]
    in: cup-1
  - id: mouthwash-1
    category: bottle
    brand: listerine
    contents: mouthwash
    position: [0.00, 0.15, 0.10]
  - id: shampoo-1
    category: bottle
    brand: "head & shoulders"
    contents: shampoo
    position: [0.15, 0.15, 0.11]
  - id: lotion-1
    category: bottle
    brand: nivea
    contents: lotion
    position: [0.28, 0.15, 0.09]
  - id: razor-1
    category: razor
    brand: gillette
    position: [0.40, 0.08, 0.01]
  - id: jar-1
    category: jar
    contents: cotton balls
    position: [-0.40, 0.15, 0.05]
  - id: floss-1
    category: floss
    brand: "oral-b"
    position: [0.05, 0.05, 0.01]
  - id: deodorant-1
    category: deodorant
    brand: dove
    position: [0.45, 0.15, 0.06]
