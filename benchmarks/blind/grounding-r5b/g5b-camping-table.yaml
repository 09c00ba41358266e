name: g5b-camping-table
batch: "grounding-r5b"
description: >
  A folding camp table with a green Coleman lantern, a Stanley thermos of
  hot coffee, a bag of marshmallows, a box of matches, a can of bug spray, a
  Swiss Army knife, a tin camping mug, two cans of baked beans, a roll of
  paper towels, a bottle of sunscreen, and a water bottle filled with water.
requests:
  - text: "Any food on the table? I'm starting to get peckish."
    kind: category
    targets: [bag-1, can-2, can-3]
    why: "Marshmallows and both cans of beans are food, even if the beans still need opening."
  - text: "Grab the Stanley, would you?"
    kind: brand
    targets: [thermos-1]
  - text: "Got anything sweet?"
    kind: property
    targets: [bag-1]
  - text: "The mosquitoes are eating me alive out here."
    kind: need
    targets: [spray-1]
  - text: "Something to drink that isn't the coffee."
    kind: negation
    targets: [bottle-2]
  - text: "What can I get the fire going with?"
    kind: use
    targets: [matches-1]
  - text: "Sunscreen or bug spray, whichever you reach first."
    kind: alternative
    targets: [bottle-1, spray-1]
  - text: "That tin one, pass it over here."
    kind: reference
    targets: [mug-1]
objects:
  - id: lantern-1
    category: lantern
    brand: coleman
    color: green
    position: [-0.40, 0.55, 0.15]
  - id: thermos-1
    category: thermos
    contents: coffee
    brand: stanley
    state: hot
    position: [-0.20, 0.45, 0.14]
  - id: bag-1
    category: bag
    contents: marshmallows
    position: [0.10, 0.40, 0.04]
  - id: matches-1
    category: matchbox
    position: [0.25, 0.20, 0.01]
  - id: spray-1
    category: can
    contents: bug spray
    position: [0.35, 0.50, 0.09]
  - id: knife-1
    category: pocket knife
    brand: swiss army
    position: [0.05, 0.15, 0.01]
  - id: mug-1
    category: mug
    material: tin
    position: [-0.25, 0.20, 0.05]
  - id: can-2
    category: can
    contents: baked beans
    position: [0.00, 0.60, 0.06]
  - id: can-3
    category: can
    contents: baked beans
    position: [0.08, 0.62, 0.06]
  - id: towels-1
    category: paper towels
    position: [0.45, 0.30, 0.12]
  - id: bottle-1
    category: bottle
    contents: sunscreen
    position: [-0.05, 0.30, 0.07]
  - id: bottle-2
    category: water bottle
    contents: water
    position: [-0.10, 0.55, 0.11]
