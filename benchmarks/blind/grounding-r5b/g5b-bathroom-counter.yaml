name: g5b-bathroom-counter
batch: "grounding-r5b"
description: >
  On the bathroom counter: a tube of Colgate toothpaste, a blue electric
  toothbrush, a glass cup with a green manual toothbrush standing in it, a
  bottle of Listerine, a razor, a can of Gillette shaving foam, a bar of
  soap on a soap dish, a hairbrush, a small bottle of Tylenol, a box of
  Band-Aids, and a jar of Vaseline.
requests:
  - text: "Can you hand me a toothbrush?"
    kind: category
    targets: [toothbrush-1, toothbrush-2]
  - text: "Could I get the Tylenol, please?"
    kind: brand
    targets: [bottle-2]
  - text: "Which stuff here is minty?"
    kind: property
    targets: [toothpaste-1, bottle-1]
    why: "Colgate toothpaste and Listerine are both mint-flavoured."
  - text: "Ow, I just nicked my finger."
    kind: need
    targets: [box-1]
    why: "A cut calls for a Band-Aid."
  - text: "The toothbrush that's not electric."
    kind: negation
    targets: [toothbrush-2]
  - text: "What've we got for shaving?"
    kind: use
    targets: [razor-1, can-1]
    why: "Both the razor and the shaving foam are for shaving."
  - text: "The one standing in the glass, pass it over."
    kind: reference
    targets: [toothbrush-2]
  - text: "Any painkiller other than the Tylenol?"
    kind: combined
    targets: []
    why: "Tylenol is the only pain medicine on the counter."
objects:
  - id: toothpaste-1
    category: toothpaste
    brand: colgate
    position: [-0.30, 0.20, 0.02]
  - id: toothbrush-1
    category: toothbrush
    kind: electric
    color: blue
    position: [-0.20, 0.35, 0.10]
  - id: cup-1
    category: cup
    material: glass
    position: [-0.05, 0.40, 0.05]
  - id: toothbrush-2
    category: toothbrush
    kind: manual
    color: green
    position: [-0.05, 0.40, 0.10]
    in: cup-1
  - id: bottle-1
    category: bottle
    contents: mouthwash
    brand: listerine
    position: [0.10, 0.50, 0.10]
  - id: razor-1
    category: razor
    position: [0.20, 0.18, 0.01]
  - id: can-1
    category: can
    contents: shaving foam
    brand: gillette
    position: [0.28, 0.45, 0.09]
  - id: dish-1
    category: soap dish
    position: [0.40, 0.30, 0.01]
  - id: soap-1
    category: soap
    position: [0.40, 0.30, 0.03]
    rests_on: dish-1
  - id: hairbrush-1
    category: hairbrush
    position: [-0.40, 0.45, 0.02]
  - id: bottle-2
    category: pill bottle
    contents: acetaminophen
    brand: tylenol
    size: small
    position: [0.05, 0.20, 0.04]
  - id: box-1
    category: box
    contents: bandages
    brand: band-aid
    position: [0.35, 0.60, 0.03]
  - id: jar-2
    category: jar
    contents: petroleum jelly
    brand: vaseline
    position: [-0.15, 0.60, 0.03]
