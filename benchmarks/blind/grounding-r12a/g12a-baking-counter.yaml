name: g12a-baking-counter
batch: "grounding-r12a"
description: >
  A baking counter: a bag of King Arthur flour, a canister of sugar, two eggs,
  a softened stick of butter, an empty glass mixing bowl, a whisk, a red
  silicone spatula, a measuring cup, a bag of Nestle Toll House chocolate
  chips, a bottle of McCormick vanilla extract, a baking sheet, an oven mitt
  and a kitchen timer.
requests:
  - text: "pass me an egg"
    kind: category
    targets: [egg-1, egg-2]
  - text: "where'd the Toll House go?"
    kind: brand
    targets: [chips-1]
  - text: "I want a taste of something sweet while I wait"
    kind: property
    targets: [sugar-1, chips-1]
    why: Vanilla extract smells sweet but tastes bitter on its own.
  - text: "the tray's coming out and it's scorching"
    kind: need
    targets: [mitt-1]
  - text: "a utensil that isn't the whisk"
    kind: negation
    targets: [spatula-1, cup-1]
  - text: "crack them into that glass one, could you bring it closer"
    kind: reference
    targets: [bowl-1]
  - text: "the timer or my phone, I need to time the cookies"
    kind: alternative
    targets: [timer-1]
    why: There is no phone; only the timer fits.
  - text: "a baking ingredient that doesn't come in a bag"
    kind: combined
    targets: [sugar-1, egg-1, egg-2, butter-1, vanilla-1]
objects:
  - id: flour-1
    category: bag
    brand: king arthur
    contents: flour
    position: [-0.55, 0.55, 0.15]
  - id: sugar-1
    category: canister
    contents: sugar
    position: [-0.40, 0.55, 0.10]
  - id: egg-1
    category: egg
    position: [-0.20, 0.25, 0.025]
  - id: egg-2
    category: egg
    position: [-0.16, 0.25, 0.025]
  - id: butter-1
    category: butter
    state: softened
    position: [-0.05, 0.30, 0.015]
  - id: bowl-1
    category: mixing bowl
    material: glass
    state: empty
    position: [0.05, 0.40, 0.07]
  - id: whisk-1
    category: whisk
    position: [0.20, 0.20, 0.02]
  - id: spatula-1
    category: spatula
    material: silicone
    color: red
    position: [0.25, 0.15, 0.01]
  - id: cup-1
    category: measuring cup
    position: [0.30, 0.35, 0.04]
  - id: chips-1
    category: bag
    brand: nestle toll house
    contents: chocolate chips
    position: [-0.25, 0.50, 0.08]
  - id: vanilla-1
    category: bottle
    brand: mccormick
    contents: vanilla extract
    position: [0.40, 0.50, 0.05]
  - id: sheet-1
    category: baking sheet
    position: [0.35, 0.65, 0.01]
  - id: mitt-1
    category: oven mitt
    position: [0.55, 0.20, 0.02]
  - id: timer-1
    category: kitchen timer
    position: [0.50, 0.40, 0.03]
