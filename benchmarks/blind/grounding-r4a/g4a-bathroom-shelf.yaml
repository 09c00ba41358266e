name: g4a-bathroom-shelf
batch: "grounding-r4a"
description: >
  A bathroom shelf with a tube of Colgate toothpaste, a blue toothbrush, a
  green toothbrush, a bottle of Listerine, a can of Gillette shaving foam, a
  disposable razor, a bar of soap, a bottle of Head & Shoulders shampoo, a jar
  of cotton balls, a pair of tweezers and a bottle of Tylenol. The Tylenol
  bottle is the one someone just took two pills from and left with the cap off.
requests:
  - text: ugh, my breath still smells of garlic from lunch
    kind: need
    targets: [bottle-1, tube-1, toothbrush-1, toothbrush-2]
    why: mouthwash, toothpaste or a toothbrush would all help with bad breath
  - text: the toothbrush that isn't blue
    kind: negation
    targets: [toothbrush-2]
  - text: I've got a splinter in my thumb, what can I get it out with?
    kind: use
    targets: [tweezers-1]
  - text: careful, is there anything sharp up there?
    kind: property
    targets: [razor-1, tweezers-1]
    why: the razor has a blade and the tweezers have sharp points
  - text: can you reach down the Head and Shoulders for me
    kind: brand
    targets: [bottle-2]
  - text: I left it open, can you bring it back so I can put the cap on
    kind: reference
    targets: [bottle-3]
    why: the description says the Tylenol bottle was left with its cap off
  - text: is there any medicine on that shelf?
    kind: category
    targets: [bottle-3]
    why: Tylenol is the only medicine; mouthwash and shampoo are toiletries
  - text: shaving foam or soap, either will do for a lather
    kind: alternative
    targets: [can-1, soap-1]
objects:
  - id: tube-1
    category: tube
    brand: colgate
    contents: toothpaste
    position: [-0.30, 0.10, 1.22]
  - id: toothbrush-1
    category: toothbrush
    color: blue
    position: [-0.22, 0.12, 1.21]
  - id: toothbrush-2
    category: toothbrush
    color: green
    position: [-0.18, 0.12, 1.21]
  - id: bottle-1
    category: bottle
    brand: listerine
    contents: mouthwash
    position: [-0.08, 0.12, 1.30]
  - id: can-1
    category: can
    brand: gillette
    contents: shaving foam
    position: [0.02, 0.10, 1.29]
  - id: razor-1
    category: razor
    kind: disposable
    position: [0.08, 0.06, 1.21]
  - id: soap-1
    category: soap
    position: [0.15, 0.08, 1.22]
  - id: bottle-2
    category: bottle
    brand: head & shoulders
    contents: shampoo
    position: [0.24, 0.12, 1.31]
  - id: jar-1
    category: jar
    contents: cotton balls
    position: [0.33, 0.12, 1.26]
  - id: tweezers-1
    category: tweezers
    position: [0.38, 0.05, 1.21]
  - id: bottle-3
    category: pill bottle
    brand: tylenol
    contents: painkillers
    state: open
    position: [0.44, 0.10, 1.25]
