name: g5a-tea-tray
batch: "grounding-r5a"
description: >
  A tea tray holds a porcelain teapot of hot Earl Grey, two teacups (one full
  of tea, one empty), a little jug of milk, a bowl of sugar cubes, a jar of
  honey with a wooden dipper standing in it, a plate with three Walkers
  shortbread biscuits, a teaspoon, a box of Twinings chamomile tea bags, and
  a tea strainer.
requests:
  - text: "Anything sweet on there?"
    kind: property
    targets: [bowl-1, jar-1, biscuit-1, biscuit-2, biscuit-3]
    why: Sugar, honey and the shortbread are all sweet.
  - text: "Could I pinch a cookie?"
    kind: category
    targets: [biscuit-1, biscuit-2, biscuit-3]
  - text: "Pass the Twinings, please."
    kind: brand
    targets: [box-1]
  - text: "This tea's far too bitter for me."
    kind: need
    targets: [bowl-1, jar-1, jug-1]
    why: Sugar or honey sweetens it, and milk softens the bitterness too.
  - text: "A cup that isn't already full."
    kind: negation
    targets: [cup-2]
  - text: "That wooden thing sticking out of the honey, hand it here."
    kind: reference
    targets: [dipper-1]
  - text: "Milk or lemon, whichever's going."
    kind: alternative
    targets: [jug-1]
    why: There is no lemon, but the milk is on the tray.
  - text: "Is there a tea without caffeine? It's getting late."
    kind: combined
    targets: [box-1]
objects:
  - id: teapot-1
    category: teapot
    material: porcelain
    contents: earl grey tea
    state: hot
    position: [-0.20, 0.35, 0.09]
  - id: cup-1
    category: teacup
    contents: tea
    state: full
    position: [0.05, 0.15, 0.04]
  - id: cup-2
    category: teacup
    state: empty
    position: [0.20, 0.15, 0.04]
  - id: jug-1
    category: jug
    contents: milk
    position: [0.00, 0.40, 0.05]
  - id: bowl-1
    category: bowl
    contents: sugar cubes
    position: [0.12, 0.40, 0.03]
  - id: jar-1
    category: jar
    contents: honey
    position: [0.25, 0.42, 0.05]
  - id: dipper-1
    category: honey dipper
    material: wood
    in: jar-1
    position: [0.25, 0.42, 0.10]
  - id: plate-1
    category: plate
    position: [0.30, 0.25, 0.01]
  - id: biscuit-1
    category: biscuit
    brand: walkers
    kind: shortbread
    rests_on: plate-1
    position: [0.28, 0.24, 0.02]
  - id: biscuit-2
    category: biscuit
    brand: walkers
    kind: shortbread
    rests_on: plate-1
    position: [0.31, 0.25, 0.02]
  - id: biscuit-3
    category: biscuit
    brand: walkers
    kind: shortbread
    rests_on: plate-1
    position: [0.34, 0.26, 0.02]
  - id: spoon-1
    category: teaspoon
    position: [0.12, 0.10, 0.005]
  - id: box-1
    category: box
    brand: twinings
    contents: chamomile tea bags
    position: [-0.35, 0.20, 0.04]
  - id: strainer-1
    category: tea strainer
    position: [-0.10, 0.15, 0.01]
