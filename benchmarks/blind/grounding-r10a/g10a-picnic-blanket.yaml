name: g10a-picnic-blanket
batch: "grounding-r10a"
description: >
  Laid out on a picnic blanket: a cooler holding two ice-cold cans of Sprite
  and an ice-cold bottle of Heineken, a thermos of hot tea, a bag of Lay's
  chips, a sandwich wrapped in foil, a bunch of grapes, a tub of hummus, a
  packet of baby wipes, a bottle of sunscreen, and a frisbee.
requests:
  - text: My fingers are all sticky from the grapes.
    kind: need
    targets: [wipes-1]
  - text: I'd love something cold to drink.
    kind: property
    targets: [can-1, can-2, bottle-1]
  - text: Something cold, but nothing with alcohol, I'm driving.
    kind: combined
    targets: [can-1, can-2]
  - text: Toss me a Sprite.
    kind: brand
    targets: [can-1, can-2]
  - text: Any Coke in the cooler?
    kind: brand
    targets: []
    why: the cooler holds only Sprite and Heineken
  - text: Something to put on my shoulders so I don't burn.
    kind: use
    targets: [bottle-2]
  - text: A drink that's not from the cooler.
    kind: negation
    targets: [thermos-1]
  - text: The beer or the tea, whichever.
    kind: alternative
    targets: [bottle-1, thermos-1]
objects:
  - id: cooler-1
    category: cooler
    position: [-0.45, 0.50, 0.18]
  - id: can-1
    category: can
    brand: sprite
    contents: lemon-lime soda
    temperature: cold
    in: cooler-1
    position: [-0.50, 0.48, 0.10]
  - id: can-2
    category: can
    brand: sprite
    contents: lemon-lime soda
    temperature: cold
    in: cooler-1
    position: [-0.44, 0.48, 0.10]
  - id: bottle-1
    category: bottle
    brand: heineken
    contents: beer
    temperature: cold
    in: cooler-1
    position: [-0.40, 0.53, 0.14]
  - id: thermos-1
    category: thermos
    contents: tea
    temperature: hot
    position: [-0.20, 0.30, 0.14]
  - id: bag-1
    category: bag
    brand: "lay's"
    contents: chips
    position: [-0.05, 0.40, 0.05]
  - id: sandwich-1
    category: sandwich
    wrapping: foil
    position: [0.08, 0.25, 0.03]
  - id: grapes-1
    category: grapes
    position: [0.18, 0.35, 0.04]
  - id: tub-1
    category: tub
    contents: hummus
    position: [0.25, 0.22, 0.03]
  - id: wipes-1
    category: wipes
    kind: baby
    position: [0.35, 0.40, 0.02]
  - id: bottle-2
    category: bottle
    contents: sunscreen
    position: [0.45, 0.20, 0.08]
  - id: frisbee-1
    category: frisbee
    position: [0.50, 0.60, 0.01]
