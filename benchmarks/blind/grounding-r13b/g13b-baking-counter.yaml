name: g13b-baking-counter
batch: "grounding-r13b"
description: >
  A baking counter holds a bag of King Arthur flour, a bag of Domino sugar, a
  carton of eggs, a softened stick of butter, a bottle of McCormick vanilla
  extract, a box of Arm & Hammer baking soda, a glass measuring cup, a wooden
  spoon, a whisk, a mixing bowl of batter, a bar of Ghirardelli dark
  chocolate, and a rolling pin.
requests:
  - text: "This dough needs flattening out."
    kind: use
    targets: [pin-1]
  - text: "Hand me a utensil."
    kind: category
    targets: [spoon-1, whisk-1]
    why: "Spoon and whisk are the stirring utensils; a rolling pin and a measuring cup are stretching it."
  - text: "The King Arthur bag, please."
    kind: brand
    targets: [bag-1]
  - text: "Something made of glass."
    kind: property
    targets: [cup-1]
  - text: "The recipe says these have to rise."
    kind: need
    targets: [box-1]
    why: "Baking soda is the leavening."
  - text: "A dry ingredient that isn't flour."
    kind: negation
    targets: [bag-2, box-1]
  - text: "Either the milk or the cream, whichever is out."
    kind: alternative
    targets: []
    why: "There is no milk or cream on the counter."
  - text: "Something sweet I can sneak a bite of that isn't raw batter."
    kind: combined
    targets: [chocolate-1]
    why: "The chocolate bar is the only sweet thing you would bite into."
objects:
  - id: bag-1
    category: bag
    brand: king arthur
    contents: flour
    position: [-0.50, 0.45, 0.12]
  - id: bag-2
    category: bag
    brand: domino
    contents: sugar
    position: [-0.38, 0.45, 0.10]
  - id: carton-1
    category: carton
    contents: eggs
    position: [-0.25, 0.30, 0.04]
  - id: butter-1
    category: butter
    state: softened
    position: [-0.12, 0.20, 0.02]
  - id: bottle-1
    category: bottle
    brand: mccormick
    contents: vanilla extract
    position: [-0.02, 0.40, 0.05]
  - id: box-1
    category: box
    brand: arm & hammer
    contents: baking soda
    position: [0.08, 0.42, 0.06]
  - id: cup-1
    category: measuring cup
    material: glass
    position: [0.15, 0.25, 0.05]
  - id: spoon-1
    category: spoon
    material: wood
    position: [0.25, 0.10, 0.01]
  - id: whisk-1
    category: whisk
    position: [0.32, 0.12, 0.02]
  - id: bowl-1
    category: mixing bowl
    contents: batter
    position: [0.30, 0.35, 0.07]
  - id: chocolate-1
    category: chocolate bar
    brand: ghirardelli
    kind: dark
    position: [0.45, 0.20, 0.01]
  - id: pin-1
    category: rolling pin
    position: [0.00, 0.12, 0.03]
