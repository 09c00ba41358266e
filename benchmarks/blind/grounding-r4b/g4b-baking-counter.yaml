name: g4b-baking-counter
batch: "grounding-r4b"
description: >
  A kitchen counter set up for baking. There is a mixing bowl of cake batter, a
  whisk, a wooden spoon, a bag of King Arthur flour, a bag of Domino sugar, a
  bag of Nestle Toll House chocolate chips, a carton of eggs, a stick of
  softened butter, a bottle of vanilla extract, a box of Arm & Hammer baking
  soda, a measuring cup, a red oven mitt, a baking tray, and a kitchen timer.
requests:
  - text: "Something to measure out half a cup of milk."
    kind: use
    targets: [cup-1]
  - text: "The cake's done and I need to get it out of that hot oven."
    kind: need
    targets: [mitt-1]
  - text: "Hand me the Arm & Hammer."
    kind: brand
    targets: [box-1]
  - text: "A bag, anything but the flour."
    kind: negation
    targets: [bag-2, bag-3]
  - text: "Anything sugary I could sneak a taste of?"
    kind: property
    targets: [bag-2, bag-3, bowl-1]
    why: "Sugar, chocolate chips and cake batter are sweet; vanilla extract is bitter on its own."
  - text: "Pass me a utensil."
    kind: category
    targets: [whisk-1, spoon-1, cup-1]
    why: "Whisk, wooden spoon and measuring cup are kitchen utensils; the mitt, tray and timer are not usually called that."
  - text: "The bowl I just cracked the eggs into, hand it here."
    kind: reference
    targets: [bowl-1]
    why: "The mixing bowl is the only bowl."
  - text: "Something to grease the tray with other than butter."
    kind: combined
    targets: []
    why: "The butter is the only fat on the counter."
objects:
  - id: bowl-1
    category: mixing bowl
    contents: cake batter
    position: [0.00, 0.35, 0.08]
  - id: whisk-1
    category: whisk
    position: [0.15, 0.20, 0.02]
  - id: spoon-1
    category: wooden spoon
    material: wood
    position: [0.20, 0.25, 0.01]
  - id: bag-1
    category: bag
    contents: flour
    brand: king arthur
    position: [-0.40, 0.55, 0.12]
  - id: bag-2
    category: bag
    contents: sugar
    brand: domino
    position: [-0.25, 0.55, 0.10]
  - id: bag-3
    category: bag
    contents: chocolate chips
    brand: nestle toll house
    position: [-0.10, 0.55, 0.06]
  - id: carton-1
    category: carton
    contents: eggs
    position: [0.35, 0.50, 0.04]
  - id: butter-1
    category: butter
    form: stick
    state: softened
    position: [0.30, 0.30, 0.02]
  - id: bottle-1
    category: bottle
    contents: vanilla extract
    position: [-0.30, 0.30, 0.05]
  - id: box-1
    category: box
    contents: baking soda
    brand: "arm & hammer"
    position: [-0.20, 0.35, 0.05]
  - id: cup-1
    category: measuring cup
    position: [0.40, 0.15, 0.04]
  - id: mitt-1
    category: oven mitt
    color: red
    position: [-0.45, 0.15, 0.02]
  - id: tray-1
    category: baking tray
    position: [0.05, 0.65, 0.01]
  - id: timer-1
    category: kitchen timer
    position: [0.50, 0.35, 0.03]
