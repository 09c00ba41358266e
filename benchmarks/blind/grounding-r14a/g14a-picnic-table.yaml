name: g14a-picnic-table
batch: "grounding-r14a"
description: >
  A picnic table in the park. A cooler holds two cans of Sprite and a bottle of
  Heineken. Next to it are a thermos of lemonade, a bag of Lay's chips and a
  bag of Doritos, a slice of watermelon, a bunch of grapes and a ham sandwich
  wrapped in foil. There is also a bottle of Banana Boat sunscreen, a can of
  Off! bug spray, a stack of paper plates and a bottle opener.
requests:
  - text: "The mosquitoes are eating me alive."
    kind: need
    targets: [spray-1]
  - text: "Chuck me the Doritos."
    kind: brand
    targets: [bag-2]
  - text: "Got anything to pop the cap off this beer?"
    kind: use
    targets: [opener-1]
  - text: "Any bananas left?"
    kind: category
    targets: []
    why: Banana Boat is sunscreen; there is no banana
  - text: "A drink that's not a soda"
    kind: negation
    targets: [bottle-1, thermos-1]
  - text: "Which one's got alcohol in it?"
    kind: property
    targets: [bottle-1]
  - text: "A cold soda out of the cooler, if there is one"
    kind: combined
    targets: [can-1, can-2]
  - text: "I'll have that thing in the foil now."
    kind: reference
    targets: [sandwich-1]
objects:
  - id: cooler-1
    category: cooler
    position: [-0.40, 0.40, 0.18]
  - id: can-1
    category: can
    brand: sprite
    contents: lemon-lime soda
    position: [-0.44, 0.40, 0.10]
    in: cooler-1
  - id: can-2
    category: can
    brand: sprite
    contents: lemon-lime soda
    position: [-0.38, 0.40, 0.10]
    in: cooler-1
  - id: bottle-1
    category: bottle
    brand: heineken
    contents: beer
    position: [-0.34, 0.42, 0.12]
    in: cooler-1
  - id: thermos-1
    category: thermos
    contents: lemonade
    position: [-0.18, 0.45, 0.15]
  - id: bag-1
    category: bag
    brand: lay's
    contents: potato chips
    position: [-0.05, 0.30, 0.06]
  - id: bag-2
    category: bag
    brand: doritos
    contents: tortilla chips
    position: [0.05, 0.30, 0.06]
  - id: watermelon-1
    category: watermelon
    state: slice
    position: [0.15, 0.20, 0.03]
  - id: grapes-1
    category: grapes
    position: [0.25, 0.22, 0.04]
  - id: sandwich-1
    category: sandwich
    kind: ham
    wrapping: foil
    position: [0.05, 0.12, 0.03]
  - id: sunscreen-1
    category: bottle
    brand: banana boat
    contents: sunscreen
    position: [0.35, 0.40, 0.08]
  - id: spray-1
    category: bug spray
    brand: "off"
    position: [0.42, 0.42, 0.09]
  - id: plates-1
    category: plate
    material: paper
    position: [0.35, 0.15, 0.02]
  - id: opener-1
    category: bottle opener
    position: [0.45, 0.10, 0.01]
