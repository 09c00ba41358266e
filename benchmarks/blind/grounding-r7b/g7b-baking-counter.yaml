name: g7b-baking-counter
batch: "grounding-r7b"
description: >
  A baking counter. There is a bag of King Arthur flour, a bag of Domino sugar,
  a carton of eggs, a bottle of McCormick vanilla extract, an empty glass mixing
  bowl and a bowl of cookie dough. For utensils there are a whisk, a red
  silicone spatula, a measuring cup and a measuring spoon. An oven mitt lies
  beside a baking sheet of cookies fresh out of the oven, along with a bar of
  Ghirardelli dark chocolate and a kitchen timer.
requests:
  - text: "Hand me a utensil, any one will do."
    kind: category
    targets: [whisk-1, spatula-1, cup-1, spoon-1]
  - text: "Pass the Ghirardelli."
    kind: brand
    targets: [bar-1]
  - text: "Something still warm from the oven."
    kind: property
    targets: [sheet-1]
  - text: "I've got to pull the next batch out of the oven."
    kind: need
    targets: [mitt-1]
  - text: "Some chocolate that isn't dark."
    kind: negation
    targets: []
    why: "The only chocolate is the dark Ghirardelli bar."
  - text: "The whisk or the spatula."
    kind: alternative
    targets: [whisk-1, spatula-1]
  - text: "Something to scrape the dough off the sides of the bowl."
    kind: use
    targets: [spatula-1]
  - text: "That bag I just opened, the sugar."
    kind: reference
    targets: [bag-2]
objects:
  - id: bag-1
    category: bag
    brand: king arthur
    contents: flour
    position: [-0.55, 0.45, 0.12]
  - id: bag-2
    category: bag
    brand: domino
    contents: sugar
    position: [-0.42, 0.45, 0.10]
  - id: carton-1
    category: carton
    contents: eggs
    position: [-0.30, 0.50, 0.04]
  - id: bottle-1
    category: bottle
    brand: mccormick
    contents: vanilla extract
    position: [-0.20, 0.55, 0.05]
  - id: bowl-1
    category: mixing bowl
    material: glass
    state: empty
    position: [-0.15, 0.25, 0.06]
  - id: bowl-2
    category: bowl
    contents: cookie dough
    position: [0.05, 0.25, 0.06]
  - id: whisk-1
    category: whisk
    position: [-0.35, 0.15, 0.02]
  - id: spatula-1
    category: spatula
    material: silicone
    color: red
    position: [-0.25, 0.12, 0.01]
  - id: cup-1
    category: measuring cup
    position: [0.15, 0.45, 0.04]
  - id: spoon-1
    category: measuring spoon
    position: [0.22, 0.40, 0.005]
  - id: mitt-1
    category: oven mitt
    position: [0.30, 0.15, 0.02]
  - id: sheet-1
    category: baking sheet
    contents: cookies
    state: hot
    position: [0.45, 0.30, 0.02]
  - id: bar-1
    category: chocolate bar
    brand: ghirardelli
    type: dark
    position: [0.25, 0.55, 0.01]
  - id: timer-1
    category: kitchen timer
    position: [0.55, 0.55, 0.03]
