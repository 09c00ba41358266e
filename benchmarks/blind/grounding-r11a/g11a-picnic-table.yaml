name: g11a-picnic-table
batch: "grounding-r11a"
description: >
  A picnic table in the park. A cooler full of ice holds two cans of Heineken
  and a bottle of Snapple peach iced tea. Around it on the table are a thermos
  of hot cocoa, a bag of Lay's chips, a tub of hummus, a bunch of grapes, a
  wedge of watermelon, a stack of paper plates, a bottle of sunscreen, a can
  of bug spray, and a frisbee.
requests:
  - text: "The mosquitoes are eating me alive out here."
    kind: need
    targets: [can-3]
  - text: "Got anything cold?"
    kind: property
    targets: [can-1, can-2, bottle-1]
    why: Everything in the ice-filled cooler is cold; nothing else is described as cold.
  - text: "Is there a Bud Light in the cooler?"
    kind: brand
    targets: []
    why: The only beer is Heineken; the request names a specific brand that is not there.
  - text: "I'm driving home later, so a drink without alcohol, please."
    kind: negation
    targets: [bottle-1, thermos-1]
  - text: "Any fruit left?"
    kind: category
    targets: [grapes-1, watermelon-1]
  - text: "I need something to dip these chips in."
    kind: use
    targets: [tub-1]
  - text: "Something hot and sweet to drink would be perfect right now."
    kind: combined
    targets: [thermos-1]
  - text: "Either the iced tea or the cocoa, whichever's easier to grab."
    kind: alternative
    targets: [bottle-1, thermos-1]
objects:
  - id: cooler-1
    category: cooler
    contents: "ice"
    position: [-0.45, 0.50, 0.18]
  - id: can-1
    category: can
    brand: "heineken"
    contents: "beer"
    state: "cold"
    in: cooler-1
    position: [-0.50, 0.50, 0.20]
  - id: can-2
    category: can
    brand: "heineken"
    contents: "beer"
    state: "cold"
    in: cooler-1
    position: [-0.44, 0.52, 0.20]
  - id: bottle-1
    category: bottle
    brand: "snapple"
    contents: "iced tea"
    flavor: "peach"
    state: "cold"
    in: cooler-1
    position: [-0.38, 0.48, 0.21]
  - id: thermos-1
    category: thermos
    contents: "hot cocoa"
    state: "hot"
    position: [-0.20, 0.30, 0.12]
  - id: bag-1
    category: bag
    brand: "lay's"
    contents: "potato chips"
    position: [0.00, 0.40, 0.06]
  - id: tub-1
    category: tub
    contents: "hummus"
    position: [0.10, 0.30, 0.03]
  - id: grapes-1
    category: grapes
    position: [0.25, 0.45, 0.04]
  - id: watermelon-1
    category: watermelon slice
    position: [0.35, 0.30, 0.04]
  - id: plates-1
    category: paper plate stack
    position: [0.45, 0.50, 0.03]
  - id: bottle-2
    category: bottle
    contents: "sunscreen"
    position: [0.55, 0.25, 0.08]
  - id: can-3
    category: spray can
    contents: "bug spray"
    position: [0.55, 0.40, 0.09]
  - id: frisbee-1
    category: frisbee
    position: [-0.10, 0.65, 0.01]
