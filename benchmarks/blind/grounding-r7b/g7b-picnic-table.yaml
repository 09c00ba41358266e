name: g7b-picnic-table
batch: "grounding-r7b"
description: >
  A picnic table in the park. There's a wicker basket, a ham sandwich and a
  peanut butter and jelly sandwich, a bag of Lay's potato chips and a wedge of
  watermelon. To drink there's a bottle of lemonade, a can of Sprite and a can
  of lime LaCroix. At the end of the table are a bottle of Banana Boat
  sunscreen, a can of OFF! bug spray and a stack of paper plates.
requests:
  - text: "Anything fizzy to drink?"
    kind: property
    targets: [can-1, can-2]
  - text: "Where's the Banana Boat? I'm starting to burn."
    kind: brand
    targets: [bottle-2]
    why: "Banana Boat is the sunscreen, not the watermelon or any fruit."
  - text: "These mosquitoes are eating me alive."
    kind: need
    targets: [can-3]
  - text: "Are there any cookies left?"
    kind: category
    targets: []
    why: "There are no cookies on the table."
  - text: "A sandwich without peanut butter, please. I'm allergic."
    kind: negation
    targets: [sandwich-1]
  - text: "Chips or watermelon, I'm not picky."
    kind: alternative
    targets: [bag-1, watermelon-1]
  - text: "Something sweet to drink that isn't fizzy."
    kind: combined
    targets: [bottle-1]
    why: "The lemonade is the only still sweet drink."
  - text: "Something I can put my food on."
    kind: use
    targets: [plate-1]
objects:
  - id: basket-1
    category: basket
    material: wicker
    position: [-0.50, 0.45, 0.12]
  - id: sandwich-1
    category: sandwich
    type: ham
    position: [-0.25, 0.25, 0.03]
  - id: sandwich-2
    category: sandwich
    type: peanut butter and jelly
    position: [-0.15, 0.25, 0.03]
  - id: bag-1
    category: bag
    brand: "lay's"
    contents: potato chips
    position: [0.00, 0.35, 0.05]
  - id: watermelon-1
    category: watermelon
    type: wedge
    position: [0.10, 0.25, 0.04]
  - id: bottle-1
    category: bottle
    contents: lemonade
    position: [0.20, 0.40, 0.12]
  - id: can-1
    category: can
    brand: sprite
    contents: lemon-lime soda
    position: [0.28, 0.30, 0.06]
  - id: can-2
    category: can
    brand: la croix
    contents: sparkling water
    flavor: lime
    position: [0.34, 0.32, 0.06]
  - id: bottle-2
    category: bottle
    brand: banana boat
    contents: sunscreen
    position: [0.48, 0.40, 0.08]
  - id: can-3
    category: can
    brand: "off!"
    contents: bug spray
    position: [0.55, 0.35, 0.09]
  - id: plate-1
    category: plate
    material: paper
    position: [0.50, 0.15, 0.02]
