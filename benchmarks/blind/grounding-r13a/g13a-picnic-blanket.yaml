name: g13a-picnic-blanket
batch: "grounding-r13a"
description: >
  A picnic spread out on a blanket in the park: a cooler holding a can of
  Sprite, a can of Heineken and a bottle of water, plus a thermos of hot tea,
  a bag of Lay's chips, a punnet of strawberries, a ham sandwich wrapped in
  foil, a bottle of Banana Boat sunscreen, a can of OFF! bug spray, a bottle
  opener and a frisbee.
requests:
  - text: "The mosquitoes are eating me alive over here."
    kind: need
    targets: [can-3]
  - text: "Chuck me the Banana Boat."
    kind: brand
    targets: [bottle-2]
    why: "Banana Boat is the sunscreen, not a banana"
  - text: "Is anything still cold?"
    kind: property
    targets: [can-1, can-2, bottle-1]
    why: "whatever is in the cooler will be cold"
  - text: "Something cold to drink that won't get me tipsy — I'm driving home."
    kind: combined
    targets: [can-1, bottle-1]
  - text: "Any snacks left?"
    kind: category
    targets: [bag-1, punnet-1, sandwich-1]
  - text: "What can I get the cap off this beer with?"
    kind: use
    targets: [opener-1]
  - text: "A drink that isn't out of the cooler."
    kind: negation
    targets: [thermos-1]
  - text: "Pass the sandwich or the crisps."
    kind: alternative
    targets: [sandwich-1, bag-1]
objects:
  - id: cooler-1
    category: cooler
    position: [-0.5, 0.6, 0.2]
  - id: can-1
    category: can
    brand: sprite
    contents: lemon-lime soda
    position: [-0.55, 0.6, 0.08]
    in: cooler-1
  - id: can-2
    category: can
    brand: heineken
    contents: beer
    position: [-0.5, 0.62, 0.08]
    in: cooler-1
  - id: bottle-1
    category: bottle
    contents: water
    position: [-0.44, 0.58, 0.11]
    in: cooler-1
  - id: thermos-1
    category: thermos
    contents: tea
    state: hot
    position: [-0.2, 0.4, 0.14]
  - id: bag-1
    category: bag
    brand: lay's
    contents: chips
    position: [0.0, 0.3, 0.06]
  - id: punnet-1
    category: punnet
    contents: strawberries
    position: [0.15, 0.35, 0.04]
  - id: sandwich-1
    category: sandwich
    flavor: ham
    wrapping: foil
    position: [0.1, 0.2, 0.03]
  - id: bottle-2
    category: bottle
    brand: banana boat
    contents: sunscreen
    position: [0.35, 0.5, 0.08]
  - id: can-3
    category: can
    brand: "off!"
    contents: bug spray
    position: [0.45, 0.55, 0.09]
  - id: opener-1
    category: bottle opener
    position: [-0.1, 0.15, 0.01]
  - id: frisbee-1
    category: frisbee
    position: [0.5, 0.2, 0.01]
