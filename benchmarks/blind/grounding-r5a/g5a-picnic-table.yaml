name: g5a-picnic-table
batch: "grounding-r5a"
description: >
  A park picnic table holds a thermos of hot black tea, a can of Sprite, a can
  of orange Fanta, a bottle of Evian water, a bag of Lay's potato chips, a
  sandwich wrapped in wax paper, a plastic tub of green grapes, a slice of
  watermelon, a bottle of Banana Boat sunscreen, a can of Off! bug spray, a
  stack of paper plates, and a frisbee.
requests:
  - text: "These mosquitoes are eating me alive."
    kind: need
    targets: [can-3]
  - text: "Toss me the Banana Boat?"
    kind: brand
    targets: [bottle-2]
  - text: "I fancy some fruit."
    kind: category
    targets: [grapes-1, watermelon-1]
  - text: "Is there anything salty to munch on?"
    kind: property
    targets: [bag-1]
    why: The chips are the salty snack; the sandwich filling is not described.
  - text: "A soda, but not the orange one."
    kind: negation
    targets: [can-1]
  - text: "Tea or water, please."
    kind: alternative
    targets: [thermos-1, bottle-1]
  - text: "Something to put my food on?"
    kind: use
    targets: [plates-1]
  - text: "Anything hot to drink that won't keep me up tonight?"
    kind: combined
    targets: []
    why: The only hot drink is black tea, which has caffeine.
objects:
  - id: thermos-1
    category: thermos
    contents: black tea
    state: hot
    position: [-0.50, 0.45, 0.13]
  - id: can-1
    category: can
    brand: sprite
    contents: lemon-lime soda
    position: [-0.38, 0.30, 0.06]
  - id: can-2
    category: can
    brand: fanta
    flavor: orange
    contents: orange soda
    position: [-0.30, 0.33, 0.06]
  - id: bottle-1
    category: bottle
    brand: evian
    contents: water
    position: [-0.20, 0.50, 0.12]
  - id: bag-1
    category: bag
    brand: lay's
    contents: potato chips
    position: [0.00, 0.40, 0.05]
  - id: sandwich-1
    category: sandwich
    position: [0.10, 0.20, 0.03]
  - id: container-1
    category: tub
    material: plastic
    position: [0.22, 0.35, 0.04]
  - id: grapes-1
    category: grapes
    color: green
    in: container-1
    position: [0.22, 0.35, 0.05]
  - id: watermelon-1
    category: watermelon
    state: sliced
    position: [0.32, 0.22, 0.03]
  - id: bottle-2
    category: bottle
    brand: banana boat
    contents: sunscreen
    position: [0.45, 0.55, 0.08]
  - id: can-3
    category: can
    brand: off!
    contents: bug spray
    position: [0.52, 0.45, 0.09]
  - id: plates-1
    category: plate
    material: paper
    state: stacked
    position: [-0.05, 0.15, 0.02]
  - id: frisbee-1
    category: frisbee
    position: [0.40, 0.10, 0.01]
