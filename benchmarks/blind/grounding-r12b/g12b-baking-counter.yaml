name: g12b-baking-counter
batch: "grounding-r12b"
description: >
  A counter set up for baking. There's a bag of King Arthur flour, a bag of
  sugar, a carton of eggs, a stick of butter softening on a butter dish, a
  bottle of vanilla extract, a whisk, a rubber spatula, a measuring cup, a
  rolling pin, an oven mitt, a bag of Nestle Toll House chocolate chips and a
  glass mixing bowl with freshly mixed cookie dough in it.
requests:
  - text: the tray's about to come out of the oven
    kind: need
    targets: [mitt-1]
  - text: something to scrape the last of the dough off the sides
    kind: use
    targets: [spatula-1]
  - text: whisk or spatula, whichever's free
    kind: alternative
    targets: [whisk-1, spatula-1]
  - text: pass the Toll House
    kind: brand
    targets: [bag-3]
  - text: okay, the dough's done - hand me the bowl I mixed it in
    kind: reference
    targets: [bowl-1]
  - text: I want something chocolatey to nibble
    kind: property
    targets: [bag-3]
  - text: the dairy that's gone soft
    kind: combined
    targets: [butter-1]
  - text: a dry ingredient other than the flour
    kind: negation
    targets: [bag-2, bag-3]
    why: sugar is the obvious one; chocolate chips are dry too
objects:
  - {id: bag-1, category: bag, brand: king arthur, contents: flour, position: [-0.55, 0.45, 0.12]}
  - {id: bag-2, category: bag, contents: sugar, position: [-0.40, 0.45, 0.10]}
  - {id: carton-1, category: carton, contents: eggs, position: [-0.25, 0.40, 0.04]}
  - {id: dish-1, category: butter dish, position: [-0.10, 0.35, 0.01]}
  - {id: butter-1, category: butter, state: soft, rests_on: dish-1, position: [-0.10, 0.35, 0.03]}
  - {id: bottle-1, category: bottle, contents: vanilla extract, position: [0.02, 0.45, 0.06]}
  - {id: whisk-1, category: whisk, position: [0.15, 0.15, 0.02]}
  - {id: spatula-1, category: spatula, material: rubber, position: [0.25, 0.15, 0.01]}
  - {id: cup-1, category: measuring cup, position: [0.35, 0.30, 0.04]}
  - {id: pin-1, category: rolling pin, position: [0.00, 0.12, 0.03]}
  - {id: mitt-1, category: oven mitt, position: [0.55, 0.15, 0.02]}
  - {id: bag-3, category: bag, brand: nestle toll house, contents: chocolate chips, position: [0.45, 0.45, 0.08]}
  - {id: bowl-1, category: mixing bowl, contents: cookie dough, material: glass, position: [0.15, 0.35, 0.07]}
