name: g5b-picnic-table
batch: "grounding-r5b"
description: >
  A picnic table with a wicker basket, a whole watermelon, a plate of sliced
  watermelon, a bag of Lay's chips, a tub of potato salad, a bottle of Heinz
  ketchup, a squeeze bottle of mustard, a bag of hot dog buns, a stack of
  paper plates, a Frisbee, a bottle of hand sanitizer, and a cooler holding a
  cold can of Sprite and a cold can of Bud Light.
requests:
  - text: "Pass a condiment down this way."
    kind: category
    targets: [bottle-1, bottle-2]
  - text: "Toss me a Bud Light, man."
    kind: brand
    targets: [can-2]
  - text: "Anything cold?"
    kind: property
    targets: [can-1, can-2]
  - text: "My fingers are all sticky from the watermelon."
    kind: need
    targets: [bottle-3]
    why: "Hand sanitizer is the only thing for cleaning hands; there are no napkins."
  - text: "A drink with no alcohol in it."
    kind: negation
    targets: [can-1]
  - text: "The one we haven't cut up yet, bring it over."
    kind: reference
    targets: [watermelon-1]
  - text: "Did anybody bring bottled water or iced tea?"
    kind: alternative
    targets: []
    why: "The only drinks are the Sprite and the Bud Light."
  - text: "Something sweet that isn't a drink."
    kind: combined
    targets: [watermelon-1, plate-1]
    why: "The watermelon, whole or sliced, is the sweet food; the Sprite is a drink."
objects:
  - id: basket-1
    category: basket
    material: wicker
    position: [-0.60, 0.50, 0.12]
  - id: watermelon-1
    category: watermelon
    state: whole
    position: [-0.30, 0.60, 0.12]
  - id: plate-1
    category: plate
    contents: sliced watermelon
    position: [-0.10, 0.30, 0.02]
  - id: bag-1
    category: bag
    contents: chips
    brand: "lay's"
    position: [0.10, 0.40, 0.05]
  - id: tub-1
    category: tub
    contents: potato salad
    position: [0.25, 0.35, 0.05]
  - id: bottle-1
    category: bottle
    contents: ketchup
    brand: heinz
    position: [0.05, 0.20, 0.10]
  - id: bottle-2
    category: squeeze bottle
    contents: mustard
    position: [0.12, 0.22, 0.10]
  - id: bag-2
    category: bag
    contents: hot dog buns
    position: [0.35, 0.55, 0.05]
  - id: plates-1
    category: paper plates
    position: [-0.30, 0.20, 0.02]
  - id: frisbee-1
    category: frisbee
    position: [0.55, 0.20, 0.01]
  - id: bottle-3
    category: bottle
    contents: hand sanitizer
    position: [-0.45, 0.25, 0.07]
  - id: cooler-1
    category: cooler
    position: [0.55, 0.60, 0.18]
  - id: can-1
    category: can
    contents: lemon-lime soda
    brand: sprite
    state: cold
    position: [0.52, 0.60, 0.10]
    in: cooler-1
  - id: can-2
    category: can
    contents: beer
    brand: bud light
    state: cold
    position: [0.58, 0.60, 0.10]
    in: cooler-1
