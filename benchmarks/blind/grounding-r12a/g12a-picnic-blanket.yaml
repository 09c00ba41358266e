name: g12a-picnic-blanket
batch: "grounding-r12a"
description: >
  A picnic blanket spread on the grass: an open wicker picnic basket, a ham and
  cheese sandwich, a peanut butter and jelly sandwich, a bag of Lay's potato
  chips, a bunch of green grapes, a slice of watermelon, a blue cooler with a
  can of lime La Croix and a can of Bud Light inside, a bottle of Tropicana
  orange juice, a bottle of Banana Boat sunscreen, an orange frisbee and a
  pack of wet wipes.
requests:
  - text: "is there any fruit left?"
    kind: category
    targets: [grapes-1, watermelon-1]
    why: Banana Boat is sunscreen, not fruit; orange juice is a drink.
  - text: "dig the La Croix out of the cooler for me"
    kind: brand
    targets: [can-1]
  - text: "my fingers are all sticky from that watermelon"
    kind: need
    targets: [wipes-1]
  - text: "a sandwich without peanut butter, I'm allergic"
    kind: negation
    targets: [sandwich-1]
  - text: "something fizzy, but nothing alcoholic, I'm driving"
    kind: combined
    targets: [can-1]
  - text: "the thing the drinks are in, can you slide it over here?"
    kind: reference
    targets: [cooler-1]
  - text: "anything we can throw around?"
    kind: use
    targets: [frisbee-1]
  - text: "my phone's about to die, anything to charge it?"
    kind: need
    targets: []
    why: Nothing on the blanket can charge a phone.
objects:
  - id: basket-1
    category: picnic basket
    material: wicker
    state: open
    position: [-0.60, 0.60, 0.15]
  - id: sandwich-1
    category: sandwich
    kind: ham and cheese
    position: [-0.30, 0.30, 0.02]
  - id: sandwich-2
    category: sandwich
    kind: peanut butter and jelly
    position: [-0.20, 0.32, 0.02]
  - id: chips-1
    category: bag
    brand: lay's
    contents: potato chips
    position: [0.00, 0.40, 0.05]
  - id: grapes-1
    category: grapes
    color: green
    position: [0.10, 0.25, 0.03]
  - id: watermelon-1
    category: watermelon
    kind: slice
    position: [0.20, 0.20, 0.02]
  - id: cooler-1
    category: cooler
    color: blue
    position: [0.55, 0.60, 0.15]
  - id: can-1
    category: can
    brand: la croix
    contents: sparkling water
    flavor: lime
    in: cooler-1
    position: [0.52, 0.60, 0.10]
  - id: can-2
    category: can
    brand: bud light
    contents: beer
    in: cooler-1
    position: [0.58, 0.60, 0.10]
  - id: bottle-1
    category: bottle
    brand: tropicana
    contents: orange juice
    position: [0.35, 0.40, 0.10]
  - id: sunscreen-1
    category: bottle
    brand: banana boat
    contents: sunscreen
    position: [-0.45, 0.20, 0.08]
  - id: frisbee-1
    category: frisbee
    color: orange
    position: [0.40, 0.10, 0.01]
  - id: wipes-1
    category: wet wipes
    position: [-0.05, 0.10, 0.02]
