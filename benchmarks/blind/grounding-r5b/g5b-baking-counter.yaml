name: g5b-baking-counter
batch: "grounding-r5b"
description: >
  A baking counter with a bag of King Arthur flour, a bag of Domino sugar, a
  carton of eggs, a stick of butter on a saucer, a glass measuring cup of
  milk, a bottle of vanilla extract, a whisk, a wooden spoon, a rubber
  spatula, a mixing bowl, a bag of Nestle Toll House chocolate chips, and a
  can of Pam cooking spray.
requests:
  - text: "Hand me a utensil, would you?"
    kind: category
    targets: [whisk-1, spoon-1, spatula-1]
  - text: "I need the Toll House."
    kind: brand
    targets: [bag-3]
  - text: "Which of these is sweet?"
    kind: property
    targets: [bag-2, bag-3]
    why: "The sugar and the chocolate chips are sweet; vanilla extract on its own is bitter."
  - text: "The cookies keep gluing themselves to the pan."
    kind: need
    targets: [can-1, butter-1]
    why: "Cooking spray or butter will grease the pan."
  - text: "A utensil, but not the wooden one."
    kind: negation
    targets: [whisk-1, spatula-1]
  - text: "The thing I measured the milk in, could you bring it?"
    kind: reference
    targets: [cup-1]
  - text: "The whisk or the spoon, whatever's handy."
    kind: alternative
    targets: [whisk-1, spoon-1]
  - text: "Something to scrape the last of the batter out of the bowl."
    kind: use
    targets: [spatula-1]
objects:
  - id: bag-1
    category: bag
    contents: flour
    brand: king arthur
    position: [-0.45, 0.55, 0.15]
  - id: bag-2
    category: bag
    contents: sugar
    brand: domino
    position: [-0.30, 0.58, 0.12]
  - id: carton-1
    category: carton
    contents: eggs
    position: [-0.10, 0.55, 0.04]
  - id: saucer-1
    category: saucer
    position: [0.10, 0.30, 0.01]
  - id: butter-1
    category: butter
    position: [0.10, 0.30, 0.03]
    rests_on: saucer-1
  - id: cup-1
    category: measuring cup
    material: glass
    contents: milk
    position: [0.25, 0.40, 0.06]
  - id: bottle-1
    category: bottle
    contents: vanilla extract
    position: [0.35, 0.55, 0.06]
  - id: whisk-1
    category: whisk
    position: [-0.20, 0.15, 0.02]
  - id: spoon-1
    category: spoon
    material: wood
    position: [-0.05, 0.15, 0.01]
  - id: spatula-1
    category: spatula
    material: rubber
    position: [0.05, 0.12, 0.01]
  - id: bowl-1
    category: mixing bowl
    position: [0.00, 0.35, 0.07]
  - id: bag-3
    category: bag
    contents: chocolate chips
    brand: toll house
    position: [0.20, 0.60, 0.06]
  - id: can-1
    category: can
    contents: cooking spray
    brand: pam
    position: [0.45, 0.30, 0.09]
