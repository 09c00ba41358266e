name: "g3a-baking-counter"
batch: "grounding-r3a"
description: >
  A kitchen counter set up for baking cookies: a bag of Gold Medal flour, a bag
  of sugar, a carton of eggs, a stick of butter, a bottle of McCormick vanilla
  extract, a whisk, a wooden spoon, a glass mixing bowl with cracked eggs in
  it, a measuring cup, a bag of Nestle Toll House chocolate chips, a baking
  sheet and an oven mitt.
requests:
  - text: "can I get something sweet? I need a little sugar rush"
    kind: "property"
    targets: ["sugar-1", "chips-1"]
  - text: "the tray's hot and I need to grab it out of the oven!"
    kind: "need"
    targets: ["mitt-1"]
  - text: "something to stir the batter with"
    kind: "use"
    targets: ["whisk-1", "spoon-1"]
  - text: "pass the toll house chips"
    kind: "brand"
    targets: ["chips-1"]
  - text: "can you pass me that thing I just cracked the eggs into"
    kind: "reference"
    targets: ["bowl-1"]
  - text: "we need baking powder, where is it"
    kind: "category"
    targets: []
    why: "there is no baking powder on the counter"
objects:
  - id: "flour-1"
    category: "bag"
    brand: "gold medal"
    contents: "flour"
    position: [-0.5, 0.55, 0.12]
  - id: "sugar-1"
    category: "bag"
    contents: "sugar"
    position: [-0.35, 0.55, 0.1]
  - id: "eggs-1"
    category: "egg carton"
    position: [-0.2, 0.4, 0.04]
  - id: "butter-1"
    category: "butter"
    position: [-0.05, 0.3, 0.02]
  - id: "vanilla-1"
    category: "bottle"
    brand: "mccormick"
    contents: "vanilla extract"
    position: [0.05, 0.5, 0.05]
  - id: "whisk-1"
    category: "whisk"
    position: [0.1, 0.15, 0.02]
  - id: "spoon-1"
    category: "wooden spoon"
    position: [0.2, 0.15, 0.015]
  - id: "bowl-1"
    category: "mixing bowl"
    material: "glass"
    contents: "eggs"
    position: [0.0, 0.25, 0.06]
  - id: "cup-1"
    category: "measuring cup"
    position: [-0.25, 0.2, 0.04]
  - id: "chips-1"
    category: "bag"
    brand: "nestle toll house"
    contents: "chocolate chips"
    position: [0.25, 0.45, 0.06]
  - id: "sheet-1"
    category: "baking sheet"
    position: [0.45, 0.3, 0.01]
  - id: "mitt-1"
    category: "oven mitt"
    rests_on: "sheet-1"
    position: [0.45, 0.3, 0.03]
