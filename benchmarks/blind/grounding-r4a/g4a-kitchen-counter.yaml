name: g4a-kitchen-counter
batch: "grounding-r4a"
description: >
  On the kitchen counter there is a can of Coca-Cola, a can of Diet Coke, a
  bottle of San Pellegrino sparkling water, a carton of orange juice, a mug of
  hot coffee, a banana, two red apples, a bread knife, a wooden spoon and a
  roll of paper towels.
requests:
  - text: grab me a soft drink, would you?
    kind: category
    targets: [can-1, can-2]
    why: the two colas are soft drinks; sparkling water and orange juice are not usually called soft drinks
  - text: I got four hours of sleep and I have a meeting in ten minutes.
    kind: need
    targets: [mug-1, can-1, can-2]
    why: they need caffeine; the coffee and both colas have it
  - text: is there any fruit that isn't an apple?
    kind: negation
    targets: [banana-1]
    why: orange juice is a drink, not a piece of fruit
  - text: toss me the Pellegrino
    kind: brand
    targets: [bottle-1]
  - text: the sauce needs stirring, find me something to do it with
    kind: use
    targets: [spoon-1]
  - text: a fizzy drink with no sugar in it
    kind: combined
    targets: [can-2, bottle-1]
    why: Diet Coke and sparkling water are fizzy and sugar-free; regular Coke has sugar
  - text: that coffee's going to go cold, hand it here
    kind: reference
    targets: [mug-1]
  - text: an apple or the banana, I don't mind which
    kind: alternative
    targets: [apple-1, apple-2, banana-1]
objects:
  - id: can-1
    category: can
    brand: coca-cola
    contents: cola
    position: [-0.45, 0.30, 0.06]
  - id: can-2
    category: can
    brand: diet coke
    contents: cola
    position: [-0.35, 0.32, 0.06]
  - id: bottle-1
    category: bottle
    brand: san pellegrino
    contents: sparkling water
    position: [-0.22, 0.40, 0.12]
  - id: carton-1
    category: carton
    contents: orange juice
    position: [-0.05, 0.45, 0.12]
  - id: mug-1
    category: mug
    contents: coffee
    state: hot
    position: [0.10, 0.20, 0.05]
  - id: banana-1
    category: banana
    position: [0.25, 0.30, 0.02]
  - id: apple-1
    category: apple
    color: red
    position: [0.35, 0.25, 0.04]
  - id: apple-2
    category: apple
    color: red
    position: [0.40, 0.32, 0.04]
  - id: knife-1
    category: knife
    kind: bread knife
    position: [0.05, 0.10, 0.01]
  - id: spoon-1
    category: spoon
    material: wood
    position: [0.20, 0.08, 0.01]
  - id: towel-1
    category: paper towel roll
    position: [0.50, 0.50, 0.13]
