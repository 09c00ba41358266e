name: g12b-bathroom-shelf
batch: "grounding-r12b"
description: >
  A bathroom shelf holding a tube of Colgate toothpaste, a blue toothbrush and a
  pink toothbrush, a bottle of Head & Shoulders shampoo, a bar of soap, a can of
  Gillette shaving foam, a disposable razor that hasn't been rinsed since it was
  last used, a box of Band-Aids, a bottle of Listerine mouthwash, a jar of cotton
  balls and a hairbrush.
requests:
  - text: ow, I just nicked my finger
    kind: need
    targets: [box-1]
  - text: where's the Listerine gone?
    kind: brand
    targets: [bottle-2]
  - text: the pink brush - the tooth one, not the hairbrush
    kind: combined
    targets: [toothbrush-2]
  - text: something minty
    kind: property
    targets: [toothpaste-1, bottle-2]
    why: toothpaste and mouthwash are the mint-flavoured things
  - text: something to get the knots out of my hair
    kind: use
    targets: [hairbrush-1]
  - text: something for my teeth that isn't toothpaste
    kind: negation
    targets: [toothbrush-1, toothbrush-2, bottle-2]
  - text: could I have a toothbrush?
    kind: category
    targets: [toothbrush-1, toothbrush-2]
  - text: I never rinsed that razor after shaving, pass it so I can clean it
    kind: reference
    targets: [razor-1]
objects:
  - {id: toothpaste-1, category: toothpaste, brand: colgate, position: [-0.50, 0.10, 0.02]}
  - {id: toothbrush-1, category: toothbrush, color: blue, position: [-0.40, 0.10, 0.01]}
  - {id: toothbrush-2, category: toothbrush, color: pink, position: [-0.34, 0.11, 0.01]}
  - {id: bottle-1, category: bottle, brand: head & shoulders, contents: shampoo, position: [-0.20, 0.12, 0.10]}
  - {id: soap-1, category: soap, position: [-0.05, 0.10, 0.02]}
  - {id: can-1, category: can, brand: gillette, contents: shaving foam, position: [0.08, 0.12, 0.09]}
  - {id: razor-1, category: razor, type: disposable, state: dirty, position: [0.16, 0.08, 0.01]}
  - {id: box-1, category: box, brand: band-aid, contents: bandages, position: [0.26, 0.11, 0.04]}
  - {id: bottle-2, category: bottle, brand: listerine, contents: mouthwash, position: [0.38, 0.12, 0.12]}
  - {id: jar-1, category: jar, contents: cotton balls, position: [0.48, 0.12, 0.06]}
  - {id: hairbrush-1, category: hairbrush, position: [0.58, 0.10, 0.02]}
