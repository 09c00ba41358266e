name: g4b-picnic
batch: "grounding-r4b"
description: >
  A picnic table in the park. There is a wicker basket holding a ham sandwich
  and a cucumber sandwich, a bowl of strawberries, a bunch of green grapes, a
  bottle of homemade lemonade, a bottle of rosé, a can of Sprite, a bag of
  Lay's chips, a stack of paper napkins, a corkscrew, a tube of Neutrogena
  sunscreen, and an orange frisbee.
requests:
  - text: "Is there any fruit?"
    kind: category
    targets: [bowl-1, grapes-1]
  - text: "A sandwich with no meat in it."
    kind: combined
    targets: [sandwich-2]
  - text: "Anything with a bit of a kick?"
    kind: property
    targets: [bottle-2]
    why: "The rosé is the only alcoholic drink."
  - text: "What can I open the wine with?"
    kind: use
    targets: [corkscrew-1]
  - text: "My shoulders are starting to burn."
    kind: need
    targets: [tube-1]
  - text: "Lemonade or Sprite, either's fine."
    kind: alternative
    targets: [bottle-1, can-1]
  - text: "Those chips you brought, pass them down."
    kind: reference
    targets: [bag-1]
  - text: "A drink that isn't fizzy."
    kind: negation
    targets: [bottle-1, bottle-2]
    why: "Homemade lemonade and rosé are still; Sprite is carbonated."
objects:
  - id: basket-1
    category: basket
    material: wicker
    position: [-0.35, 0.45, 0.12]
  - id: sandwich-1
    category: sandwich
    kind: ham
    position: [-0.38, 0.45, 0.06]
    in: basket-1
  - id: sandwich-2
    category: sandwich
    kind: cucumber
    position: [-0.32, 0.45, 0.06]
    in: basket-1
  - id: bowl-1
    category: bowl
    contents: strawberries
    position: [0.00, 0.30, 0.04]
  - id: grapes-1
    category: grapes
    color: green
    position: [0.15, 0.35, 0.03]
  - id: bottle-1
    category: bottle
    contents: lemonade
    kind: homemade
    position: [0.30, 0.55, 0.12]
  - id: bottle-2
    category: bottle
    contents: rosé wine
    position: [0.40, 0.55, 0.15]
  - id: can-1
    category: can
    contents: lemon-lime soda
    brand: sprite
    position: [0.45, 0.30, 0.06]
  - id: bag-1
    category: bag
    contents: chips
    brand: "lay's"
    position: [-0.10, 0.15, 0.03]
  - id: napkin-1
    category: napkin
    material: paper
    arrangement: stack
    position: [0.20, 0.10, 0.01]
  - id: corkscrew-1
    category: corkscrew
    position: [0.35, 0.15, 0.01]
  - id: tube-1
    category: tube
    contents: sunscreen
    brand: neutrogena
    position: [-0.45, 0.15, 0.02]
  - id: frisbee-1
    category: frisbee
    color: orange
    position: [0.05, 0.60, 0.01]
