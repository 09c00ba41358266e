name: g4b-hotel-minibar
batch: "grounding-r4b"
description: >
  The top of a hotel minibar. There is a can of Coca-Cola, a can of Diet Coke,
  a bottle of Evian, a miniature bottle of Absolut vodka, a miniature bottle of
  Johnnie Walker whisky, a can of Heineken, a can of Pringles, a Toblerone, a
  bag of Planters peanuts, a bottle of Tropicana orange juice, and a box of Tic
  Tacs.
requests:
  - text: "Is there a Snickers in there?"
    kind: brand
    targets: []
    why: "The only chocolate is the Toblerone."
  - text: "Anything alcoholic?"
    kind: property
    targets: [bottle-2, bottle-3, can-3]
  - text: "A cola, not the diet one."
    kind: negation
    targets: [can-1]
  - text: "I could go for a soda."
    kind: category
    targets: [can-1, can-2]
  - text: "My breath is awful and I've got a meeting in five minutes."
    kind: need
    targets: [box-1]
  - text: "Something to drink with no sugar and no alcohol."
    kind: combined
    targets: [bottle-1, can-2]
    why: "Water and Diet Coke; the orange juice has sugar."
  - text: "Peanuts or Pringles, I'm not picky."
    kind: alternative
    targets: [bag-1, can-4]
  - text: "That tiny whisky bottle, let me have a look at it."
    kind: reference
    targets: [bottle-3]
objects:
  - id: can-1
    category: can
    contents: cola
    brand: coca-cola
    position: [-0.30, 0.20, 0.06]
  - id: can-2
    category: can
    contents: diet cola
    brand: diet coke
    position: [-0.22, 0.22, 0.06]
  - id: bottle-1
    category: bottle
    contents: water
    brand: evian
    position: [-0.10, 0.30, 0.11]
  - id: bottle-2
    category: miniature bottle
    contents: vodka
    brand: absolut
    position: [0.05, 0.15, 0.05]
  - id: bottle-3
    category: miniature bottle
    contents: whisky
    brand: johnnie walker
    position: [0.10, 0.16, 0.05]
  - id: can-3
    category: can
    contents: beer
    brand: heineken
    position: [0.20, 0.25, 0.06]
  - id: can-4
    category: can
    contents: chips
    brand: pringles
    position: [0.35, 0.30, 0.12]
  - id: bar-1
    category: chocolate bar
    brand: toblerone
    position: [0.30, 0.10, 0.02]
  - id: bag-1
    category: bag
    contents: peanuts
    brand: planters
    position: [-0.40, 0.10, 0.02]
  - id: bottle-4
    category: bottle
    contents: orange juice
    brand: tropicana
    position: [0.00, 0.40, 0.09]
  - id: box-1
    category: box
    contents: mints
    brand: tic tac
    position: [0.40, 0.12, 0.01]
