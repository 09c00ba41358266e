name: g13a-baking-counter
batch: "grounding-r13a"
description: >
  A baking counter with a bag of King Arthur flour, a bag of white sugar, a
  bag of brown sugar, a carton of eggs, a stick of butter, a bottle of
  McCormick vanilla extract, a glass mixing bowl full of batter, a whisk, a
  rubber spatula, a set of measuring cups, a baking sheet, a pair of oven
  mitts, a bag of Nestlé Toll House chocolate chips and a kitchen timer.
requests:
  - text: "The Toll House chips, please."
    kind: brand
    targets: [bag-4]
  - text: "Sugar — not the brown one."
    kind: negation
    targets: [bag-2]
  - text: "I need to get the last of the batter off the sides of the bowl."
    kind: use
    targets: [spatula-1]
  - text: "The cookies are coming out and that tray will be scorching."
    kind: need
    targets: [mitts-1]
  - text: "Anything chocolatey?"
    kind: property
    targets: [bag-4]
  - text: "I was mixing in that bowl a second ago — slide it back to me."
    kind: reference
    targets: [bowl-1]
  - text: "Is there any baking powder out?"
    kind: category
    targets: []
    why: "no baking powder on the counter"
  - text: "A whisk or a fork, something to beat these eggs."
    kind: alternative
    targets: [whisk-1]
objects:
  - id: bag-1
    category: bag
    brand: king arthur
    contents: flour
    position: [-0.5, 0.6, 0.15]
  - id: bag-2
    category: bag
    contents: sugar
    color: white
    position: [-0.35, 0.6, 0.12]
  - id: bag-3
    category: bag
    contents: brown sugar
    position: [-0.22, 0.6, 0.1]
  - id: carton-1
    category: carton
    contents: eggs
    position: [-0.05, 0.55, 0.04]
  - id: butter-1
    category: butter
    position: [0.05, 0.45, 0.02]
  - id: bottle-1
    category: bottle
    brand: mccormick
    contents: vanilla extract
    position: [0.12, 0.55, 0.05]
  - id: bowl-1
    category: mixing bowl
    material: glass
    contents: batter
    position: [0.0, 0.3, 0.07]
  - id: whisk-1
    category: whisk
    position: [0.15, 0.2, 0.02]
  - id: spatula-1
    category: spatula
    material: rubber
    position: [0.22, 0.22, 0.01]
  - id: cups-1
    category: measuring cup
    position: [-0.2, 0.3, 0.03]
  - id: sheet-1
    category: baking sheet
    position: [0.4, 0.4, 0.01]
  - id: mitts-1
    category: oven mitt
    position: [0.55, 0.2, 0.02]
  - id: bag-4
    category: bag
    brand: toll house
    contents: chocolate chips
    position: [0.3, 0.6, 0.08]
  - id: timer-1
    category: kitchen timer
    position: [0.5, 0.6, 0.03]
