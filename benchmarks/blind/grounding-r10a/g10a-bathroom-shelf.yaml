name: g10a-bathroom-shelf
batch: "grounding-r10a"
description: >
  On the bathroom shelf: a tube of Colgate toothpaste, a blue toothbrush and a
  pink toothbrush, a bottle of Head & Shoulders shampoo, a bar of soap in a
  soap dish, a can of Gillette shaving foam, a disposable razor, a jar of
  cotton balls, and a bottle of Listerine.
requests:
  - text: I had garlic bread for lunch and my breath is awful.
    kind: need
    targets: [bottle-2, tube-1, toothbrush-1, toothbrush-2]
    why: mouthwash, toothpaste or a toothbrush all help with bad breath
  - text: Could you pass the Listerine?
    kind: brand
    targets: [bottle-2]
  - text: I need a toothbrush.
    kind: category
    targets: [toothbrush-1, toothbrush-2]
  - text: The toothbrush that isn't pink.
    kind: negation
    targets: [toothbrush-1]
  - text: Is there anything I could dry my hair with?
    kind: use
    targets: []
    why: there is no towel or hair dryer on the shelf
  - text: Hand me something minty.
    kind: property
    targets: [tube-1, bottle-2]
  - text: Shampoo or soap, I'm not picky.
    kind: alternative
    targets: [bottle-1, soap-1]
  - text: Something to wash with that doesn't come in a bottle.
    kind: combined
    targets: [soap-1]
    why: the shampoo is bottled; the bar of soap is not; shaving foam is for shaving
objects:
  - id: tube-1
    category: tube
    brand: colgate
    contents: toothpaste
    position: [-0.40, 0.15, 0.02]
  - id: toothbrush-1
    category: toothbrush
    color: blue
    position: [-0.30, 0.14, 0.01]
  - id: toothbrush-2
    category: toothbrush
    color: pink
    position: [-0.26, 0.16, 0.01]
  - id: bottle-1
    category: bottle
    brand: "head & shoulders"
    contents: shampoo
    position: [-0.10, 0.18, 0.10]
  - id: dish-1
    category: soap dish
    position: [0.05, 0.15, 0.01]
  - id: soap-1
    category: soap
    kind: bar
    in: dish-1
    position: [0.05, 0.15, 0.03]
  - id: can-1
    category: can
    brand: gillette
    contents: shaving foam
    position: [0.18, 0.17, 0.09]
  - id: razor-1
    category: razor
    kind: disposable
    position: [0.26, 0.12, 0.01]
  - id: jar-1
    category: jar
    contents: cotton balls
    position: [0.36, 0.16, 0.06]
  - id: bottle-2
    category: bottle
    brand: listerine
    contents: mouthwash
    position: [0.46, 0.18, 0.11]
