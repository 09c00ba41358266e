name: g6a-picnic-table
batch: "grounding-r6a"
description: >
  A picnic table with a cooler holding a can of lime La Croix and a bottle of
  lemonade, a thermos of hot coffee, a ham sandwich and a peanut butter and
  jelly sandwich, a bag of Lay's potato chips, a bunch of grapes, a slice of
  watermelon, a bottle of Banana Boat sunscreen, a can of OFF! bug spray and
  a pack of paper napkins.
requests:
  - text: The mosquitoes are eating me alive out here.
    kind: need
    targets: [can-2]
  - text: Is there any Banana Boat left? Pass it over.
    kind: brand
    targets: [bottle-2]
  - text: I'd love some fruit.
    kind: category
    targets: [grapes-1, watermelon-1]
    why: Banana Boat is sunscreen, not fruit.
  - text: Anything cold to drink?
    kind: property
    targets: [can-1, bottle-1]
    why: The drinks in the cooler are the cold ones; the coffee is hot.
  - text: A sandwich without peanut butter, I'm allergic.
    kind: negation
    targets: [sandwich-1]
  - text: Chips or grapes, honestly either.
    kind: alternative
    targets: [bag-1, grapes-1]
  - text: Got anything sparkling that isn't sweet?
    kind: combined
    targets: [can-1]
    why: La Croix is unsweetened sparkling water; lemonade is sweet.
  - text: That thermos, is it still hot? Give it here.
    kind: reference
    targets: [thermos-1]
objects:
  - id: cooler-1
    category: cooler
    position: [-0.5, 0.5, 0.18]
  - id: can-1
    category: can
    brand: la croix
    contents: sparkling water
    flavor: lime
    position: [-0.55, 0.5, 0.1]
    in: cooler-1
  - id: bottle-1
    category: bottle
    contents: lemonade
    position: [-0.45, 0.5, 0.12]
    in: cooler-1
  - id: thermos-1
    category: thermos
    contents: coffee
    state: hot
    position: [-0.2, 0.4, 0.12]
  - id: sandwich-1
    category: sandwich
    kind: ham
    position: [0.0, 0.25, 0.03]
  - id: sandwich-2
    category: sandwich
    kind: peanut butter and jelly
    position: [0.1, 0.25, 0.03]
  - id: bag-1
    category: bag
    brand: lay's
    contents: potato chips
    position: [0.25, 0.35, 0.08]
  - id: grapes-1
    category: grapes
    position: [0.35, 0.2, 0.04]
  - id: watermelon-1
    category: watermelon
    state: sliced
    position: [0.45, 0.3, 0.03]
  - id: bottle-2
    category: bottle
    brand: banana boat
    contents: sunscreen
    position: [0.55, 0.5, 0.08]
  - id: can-2
    category: can
    brand: "off!"
    contents: bug spray
    position: [0.6, 0.55, 0.09]
  - id: pack-1
    category: pack
    contents: paper napkins
    position: [-0.05, 0.45, 0.02]
