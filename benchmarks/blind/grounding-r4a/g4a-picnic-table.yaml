name: g4a-picnic-table
batch: "grounding-r4a"
description: >
  A picnic table in the park. A cooler bag holds two cold cans of Sprite and a
  cold bottle of Heineken. On the table are a bag of Lay's chips, a bag of
  Doritos, a plastic tub of strawberries, a wedge of watermelon, a tube of
  sunscreen, a bottle of bug spray, a Swiss Army knife and a stack of paper
  plates.
requests:
  - text: chuck me a Sprite
    kind: brand
    targets: [can-1, can-2]
  - text: I'm craving something crunchy
    kind: property
    targets: [bag-1, bag-2]
  - text: the mosquitoes are eating me alive out here
    kind: need
    targets: [bottle-2]
  - text: my fingers are all sticky from the watermelon
    kind: need
    targets: []
    why: there are no napkins, wipes or water to wash with; paper plates are not for wiping hands
  - text: something cold that won't get me tipsy, I'm driving home
    kind: combined
    targets: [can-1, can-2]
  - text: find me something to halve these strawberries with
    kind: use
    targets: [knife-1]
  - text: Lay's or Doritos, surprise me
    kind: alternative
    targets: [bag-1, bag-2]
  - text: I'd love some fruit
    kind: category
    targets: [tub-1, watermelon-1]
objects:
  - id: cooler-1
    category: cooler bag
    position: [-0.50, 0.40, 0.15]
  - id: can-1
    category: can
    brand: sprite
    contents: lemon-lime soda
    state: cold
    in: cooler-1
    position: [-0.53, 0.38, 0.08]
  - id: can-2
    category: can
    brand: sprite
    contents: lemon-lime soda
    state: cold
    in: cooler-1
    position: [-0.47, 0.38, 0.08]
  - id: bottle-1
    category: bottle
    brand: heineken
    contents: beer
    state: cold
    in: cooler-1
    position: [-0.50, 0.44, 0.12]
  - id: bag-1
    category: bag
    brand: lay's
    contents: potato chips
    position: [-0.20, 0.30, 0.08]
  - id: bag-2
    category: bag
    brand: doritos
    contents: tortilla chips
    position: [-0.05, 0.32, 0.08]
  - id: tub-1
    category: tub
    material: plastic
    contents: strawberries
    position: [0.10, 0.25, 0.04]
  - id: watermelon-1
    category: watermelon
    kind: wedge
    position: [0.25, 0.28, 0.05]
  - id: tube-1
    category: tube
    contents: sunscreen
    position: [0.40, 0.15, 0.02]
  - id: bottle-2
    category: bottle
    contents: bug spray
    position: [0.45, 0.35, 0.08]
  - id: knife-1
    category: pocket knife
    brand: swiss army
    position: [0.15, 0.10, 0.01]
  - id: plates-1
    category: paper plate
    kind: stack
    position: [0.00, 0.50, 0.02]
