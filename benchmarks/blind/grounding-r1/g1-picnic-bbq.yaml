name: g1-picnic-bbq
batch: grounding-r1
description: >-
  Picnic table at a barbecue: a plate of hot dogs, a plate of burgers, a bottle of Heinz ketchup,
  a bottle of Sweet Baby Ray's barbecue sauce, a jar of pickle relish, a bag of Lay's chips,
  a pair of metal tongs, a bottle of Bud Light, a can of Sprite and a citronella candle.
requests:
- text: something to flip the burgers with
  targets: [tongs-1]
  kind: use
- text: a condiment that isn't ketchup
  targets: [bbq-1, relish-1]
  kind: negation
- text: the mosquitoes are eating me alive
  targets: [candle-1]
  kind: need
- text: a beer
  targets: [budlight-1]
  kind: category
- text: the Lay's
  targets: [lays-1]
  kind: brand
objects:
- id: hotdogs-1
  category: plate
  position: [-0.495, 0.189, 0.01]
  contents: hot dogs
- id: burgers-1
  category: plate
  position: [-0.322, 0.197, 0.01]
  contents: burgers
- id: ketchup-1
  category: bottle
  position: [-0.151, 0.176, 0.12]
  brand: heinz
  contents: ketchup
- id: bbq-1
  category: bottle
  position: [-0.015, 0.194, 0.12]
  brand: sweet baby ray's
  contents: barbecue sauce
- id: relish-1
  category: jar
  position: [0.178, 0.22, 0.06]
  contents: pickle relish
- id: lays-1
  category: bag
  position: [0.324, 0.223, 0.09]
  brand: lay's
  contents: chips
- id: tongs-1
  category: tongs
  position: [0.485, 0.196, 0.04]
  material: metal
- id: budlight-1
  category: bottle
  position: [-0.486, 0.39, 0.12]
  brand: bud light
  contents: beer
- id: sprite-1
  category: can
  position: [-0.311, 0.419, 0.06]
  brand: sprite
- id: candle-1
  category: candle
  position: [-0.155, 0.428, 0.04]
  scent: citronella
