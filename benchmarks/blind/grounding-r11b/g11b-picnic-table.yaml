name: g11b-picnic-table
batch: "grounding-r11b"
description: >
  A picnic table in the park. A blue cooler holds a cold can of lime La Croix
  and a can of Budweiser. Beside it are a strawberry Capri Sun pouch, a ham and
  cheese sandwich wrapped in foil, a bag of Lay's potato chips, a plastic tub
  of grapes, a slice of watermelon, a bottle of Banana Boat sunscreen, a can of
  OFF! bug spray, a Swiss Army knife, and a pack of wet wipes.
requests:
  - text: "The mosquitoes are eating me alive out here."
    kind: need
    targets: [can-3]
  - text: "Is there a La Croix in the cooler? I'll have that."
    kind: brand
    targets: [can-1]
  - text: "Anything salty to munch on?"
    kind: property
    targets: [bag-1, sandwich-1]
    why: "Chips are salty, and a ham and cheese sandwich is savoury and salty."
  - text: "Can you pass me that thing wrapped in foil?"
    kind: reference
    targets: [sandwich-1]
  - text: "I'd love some fruit."
    kind: category
    targets: [tub-1, watermelon-1]
  - text: "Got anything I can cut this sandwich in half with?"
    kind: use
    targets: [knife-1]
  - text: "Something cold to drink that won't get me tipsy."
    kind: combined
    targets: [can-1]
    why: "Only the cooler cans are cold; the Budweiser is beer."
  - text: "Any juice that isn't strawberry?"
    kind: negation
    targets: []
    why: "The only juice is the strawberry Capri Sun."
objects:
  - id: cooler-1
    category: cooler
    color: blue
    position: [-0.45, 0.45, 0.18]
  - id: can-1
    category: can
    brand: "la croix"
    contents: sparkling water
    flavor: lime
    state: cold
    position: [-0.48, 0.45, 0.08]
    in: cooler-1
  - id: can-2
    category: can
    brand: "budweiser"
    contents: beer
    position: [-0.42, 0.45, 0.08]
    in: cooler-1
  - id: pouch-1
    category: juice pouch
    brand: "capri sun"
    flavor: strawberry
    position: [-0.20, 0.30, 0.06]
  - id: sandwich-1
    category: sandwich
    kind: ham and cheese
    state: wrapped in foil
    position: [0.00, 0.20, 0.03]
  - id: bag-1
    category: bag
    brand: "lay's"
    contents: potato chips
    position: [0.15, 0.35, 0.06]
  - id: tub-1
    category: tub
    contents: grapes
    material: plastic
    position: [0.30, 0.25, 0.04]
  - id: watermelon-1
    category: watermelon
    state: sliced
    position: [0.10, 0.12, 0.03]
  - id: bottle-1
    category: bottle
    brand: "banana boat"
    contents: sunscreen
    position: [0.40, 0.50, 0.08]
  - id: can-3
    category: can
    brand: "off!"
    contents: bug spray
    position: [0.48, 0.45, 0.09]
  - id: knife-1
    category: pocket knife
    brand: "swiss army"
    position: [-0.10, 0.10, 0.01]
  - id: pack-1
    category: pack
    contents: wet wipes
    position: [0.35, 0.10, 0.02]
