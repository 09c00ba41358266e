name: g7a-picnic-table
batch: "grounding-r7a"
description: >
  A picnic table in a park. A small cooler full of ice holds a can of lime La
  Croix, a can of Bud Light and a bottle of orange Gatorade. On the table are a
  bag of Lay's chips, a plate of watermelon slices, a wrapped sandwich, a tube
  of Banana Boat sunscreen, a can of OFF! bug spray, a frisbee, a pack of paper
  napkins and a thermos of lemonade.
requests:
  - kind: need
    text: the mosquitoes are eating me alive out here
    targets: [can-3]
  - kind: brand
    text: toss me the Lay's
    targets: [bag-1]
  - kind: property
    text: anything fizzy in the cooler?
    targets: [can-1, can-2]
  - kind: category
    text: I'm after a snack
    targets: [bag-1, plate-1, sandwich-1]
  - kind: negation
    text: something to drink that's not booze
    targets: [can-1, bottle-1, thermos-1]
  - kind: combined
    text: a cold canned drink with no alcohol
    targets: [can-1]
    why: Both cans are cold in the cooler, but the Bud Light is beer.
  - kind: use
    text: got anything we can throw around with the dog?
    targets: [frisbee-1]
  - kind: alternative
    text: pass me a Gatorade or a Powerade
    targets: [bottle-1]
    why: Only a Gatorade is here.
objects:
  - id: cooler-1
    category: cooler
    contents: ice
    position: [-0.45, 0.50, 0.15]
  - id: can-1
    category: can
    brand: la croix
    contents: sparkling water
    flavor: lime
    state: cold
    position: [-0.50, 0.50, 0.12]
    in: cooler-1
  - id: can-2
    category: can
    brand: bud light
    contents: beer
    state: cold
    position: [-0.42, 0.52, 0.12]
    in: cooler-1
  - id: bottle-1
    category: bottle
    brand: gatorade
    flavor: orange
    state: cold
    position: [-0.45, 0.45, 0.14]
    in: cooler-1
  - id: bag-1
    category: bag of chips
    brand: lay's
    position: [0.00, 0.40, 0.05]
  - id: plate-1
    category: plate
    contents: watermelon slices
    position: [0.15, 0.25, 0.02]
  - id: sandwich-1
    category: sandwich
    state: wrapped
    position: [0.30, 0.35, 0.03]
  - id: sunscreen-1
    category: sunscreen
    brand: banana boat
    position: [0.45, 0.20, 0.02]
  - id: can-3
    category: bug spray
    brand: "off!"
    position: [0.55, 0.30, 0.08]
  - id: frisbee-1
    category: frisbee
    position: [0.20, 0.60, 0.01]
  - id: napkins-1
    category: napkins
    material: paper
    position: [-0.15, 0.20, 0.02]
  - id: thermos-1
    category: thermos
    contents: lemonade
    position: [-0.20, 0.55, 0.13]
