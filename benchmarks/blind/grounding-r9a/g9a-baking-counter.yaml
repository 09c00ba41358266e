name: g9a-baking-counter
batch: "grounding-r9a"
description: >
  A baking counter with a bag of King Arthur flour, a bag of caster sugar, a
  box of six eggs, a block of butter, a bottle of vanilla extract, a glass
  mixing bowl with batter in it, a whisk, a silicone spatula, a set of
  measuring spoons, a rolling pin, and a bar of dark chocolate.
requests:
  - text: an egg
    kind: category
    targets: [eggs-1]
    why: the eggs are only described as a box of six, so the box stands in for one
  - text: pass the King Arthur
    kind: brand
    targets: [flour-1]
  - text: something to scrape the bowl clean
    kind: use
    targets: [spatula-1]
  - text: anything I could nibble on while this bakes
    kind: property
    targets: [chocolate-1, sugar-1, bowl-1]
    why: the chocolate is the obvious one; some would lick the batter or sugar
  - text: hand me the bowl I mixed the batter in
    kind: reference
    targets: [bowl-1]
  - text: the whisk or the spatula
    kind: alternative
    targets: [whisk-1, spatula-1]
  - text: a utensil, but not one for stirring
    kind: negation
    targets: [spoons-1, pin-1]
    why: whisk and spatula stir; measuring spoons and the rolling pin don't
  - text: brown sugar
    kind: combined
    targets: []
    why: the only sugar is caster sugar
objects:
  - {id: flour-1, category: flour, brand: king arthur, position: [-0.50, 0.40, 0.12]}
  - {id: sugar-1, category: sugar, kind: caster, position: [-0.35, 0.40, 0.10]}
  - {id: eggs-1, category: egg box, contents: eggs, position: [-0.20, 0.35, 0.04]}
  - {id: butter-1, category: butter, position: [-0.10, 0.25, 0.02]}
  - {id: vanilla-1, category: vanilla extract, position: [0.00, 0.40, 0.06]}
  - {id: bowl-1, category: mixing bowl, material: glass, contents: batter, position: [0.10, 0.25, 0.07]}
  - {id: whisk-1, category: whisk, position: [0.25, 0.20, 0.02]}
  - {id: spatula-1, category: spatula, material: silicone, position: [0.30, 0.15, 0.01]}
  - {id: spoons-1, category: measuring spoons, position: [0.35, 0.30, 0.01]}
  - {id: pin-1, category: rolling pin, position: [0.45, 0.20, 0.03]}
  - {id: chocolate-1, category: chocolate bar, kind: dark, position: [0.50, 0.35, 0.01]}
