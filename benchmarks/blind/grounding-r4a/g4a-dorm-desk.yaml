name: g4a-dorm-desk
batch: "grounding-r4a"
description: >
  A dorm room desk with a can of Red Bull, a bottle of Mountain Dew, a mug of
  coffee left over from last night and now cold, a bag of Takis, an apple, a
  TI-84 calculator, a yellow pencil, a black Pilot gel pen, a red Pilot gel
  pen, a stack of index cards, a pair of AirPods in their case and a laptop.
requests:
  - text: the Pilot that isn't red
    kind: combined
    targets: [pen-1]
  - text: something spicy to snack on
    kind: property
    targets: [bag-1]
  - text: I've got to crunch a bunch of numbers for this stats problem
    kind: need
    targets: [calculator-1, laptop-1]
    why: the calculator is made for it, but the laptop could do the sums too
  - text: Red Bull or the Dew, whichever's closer
    kind: alternative
    targets: [can-1, bottle-1]
  - text: pass me an energy drink
    kind: category
    targets: [can-1]
    why: Mountain Dew is a caffeinated soda, not usually called an energy drink
  - text: that coffee's been sitting there since last night, get it out of my sight
    kind: reference
    targets: [mug-1]
  - text: I want to make flashcards for my exam
    kind: use
    targets: [cards-1]
    why: index cards are what flashcards are made of; a pen or pencil alone would not do
  - text: something to eat that isn't junk food
    kind: negation
    targets: [apple-1]
objects:
  - id: can-1
    category: can
    brand: red bull
    contents: energy drink
    position: [-0.50, 0.35, 0.06]
  - id: bottle-1
    category: bottle
    brand: mountain dew
    contents: soda
    position: [-0.40, 0.38, 0.12]
  - id: mug-1
    category: mug
    contents: coffee
    state: cold
    position: [-0.30, 0.20, 0.05]
  - id: bag-1
    category: bag
    brand: takis
    contents: tortilla chips
    position: [0.45, 0.40, 0.08]
  - id: apple-1
    category: apple
    position: [0.40, 0.20, 0.04]
  - id: calculator-1
    category: calculator
    brand: ti-84
    position: [0.25, 0.15, 0.01]
  - id: pencil-1
    category: pencil
    color: yellow
    position: [-0.15, 0.10, 0.01]
  - id: pen-1
    category: pen
    kind: gel pen
    brand: pilot
    color: black
    position: [-0.08, 0.10, 0.01]
  - id: pen-2
    category: pen
    kind: gel pen
    brand: pilot
    color: red
    position: [-0.02, 0.10, 0.01]
  - id: cards-1
    category: index cards
    kind: stack
    position: [0.10, 0.25, 0.01]
  - id: case-1
    category: earbud case
    position: [0.30, 0.35, 0.02]
  - id: earbuds-1
    category: earbuds
    brand: airpods
    in: case-1
    position: [0.30, 0.35, 0.02]
  - id: laptop-1
    category: laptop
    position: [0.00, 0.45, 0.01]
