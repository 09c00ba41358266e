name: g14a-baking-counter
batch: "grounding-r14a"
description: >
  Mid-bake on the kitchen counter: a bag of King Arthur flour, a bag of Domino
  sugar, a carton of eggs, a stick of softened butter, a bottle of McCormick
  vanilla extract and a box of Arm & Hammer baking soda. There is a whisk, a
  wooden spoon, a glass mixing bowl with batter in it, a set of measuring cups,
  a rolling pin, an oven mitt, a tray of cookies hot out of the oven and a jar
  of chocolate chips.
requests:
  - text: "I'm about to pull the other tray out, I'll need to protect my hand."
    kind: need
    targets: [mitt-1]
  - text: "Pass the Arm & Hammer."
    kind: brand
    targets: [box-1]
  - text: "Something to beat the eggs with"
    kind: use
    targets: [whisk-1, spoon-1]
    why: a whisk is best but a wooden spoon will do
  - text: "Some kind of sweetener"
    kind: category
    targets: [bag-2]
  - text: "The white powder that isn't sugar"
    kind: negation
    targets: [bag-1, box-1]
  - text: "Bring me the bowl I just mixed the batter in."
    kind: reference
    targets: [bowl-1]
  - text: "Either the rolling pin or the wooden spoon"
    kind: alternative
    targets: [pin-1, spoon-1]
  - text: "Careful, what's still hot?"
    kind: property
    targets: [tray-1]
objects:
  - id: bag-1
    category: bag
    brand: king arthur
    contents: flour
    position: [-0.45, 0.50, 0.15]
  - id: bag-2
    category: bag
    brand: domino
    contents: sugar
    position: [-0.32, 0.50, 0.14]
  - id: carton-1
    category: carton
    contents: eggs
    position: [-0.20, 0.45, 0.04]
  - id: butter-1
    category: butter
    state: softened
    position: [-0.10, 0.30, 0.02]
  - id: bottle-1
    category: bottle
    brand: mccormick
    contents: vanilla extract
    position: [-0.02, 0.50, 0.06]
  - id: box-1
    category: box
    brand: arm & hammer
    contents: baking soda
    position: [0.06, 0.50, 0.06]
  - id: whisk-1
    category: whisk
    position: [0.00, 0.15, 0.02]
  - id: spoon-1
    category: spoon
    material: wood
    position: [0.08, 0.12, 0.01]
  - id: bowl-1
    category: mixing bowl
    material: glass
    contents: batter
    position: [0.18, 0.30, 0.07]
  - id: cups-1
    category: measuring cup
    position: [-0.25, 0.20, 0.03]
  - id: pin-1
    category: rolling pin
    position: [-0.05, 0.05, 0.03]
  - id: mitt-1
    category: oven mitt
    position: [0.35, 0.10, 0.02]
  - id: tray-1
    category: baking tray
    contents: cookies
    state: hot
    position: [0.38, 0.35, 0.02]
  - id: jar-1
    category: jar
    contents: chocolate chips
    position: [0.25, 0.55, 0.06]
