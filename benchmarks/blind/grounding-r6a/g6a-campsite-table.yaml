name: g6a-campsite-table
batch: "grounding-r6a"
description: >
  A campsite picnic table with a camp stove with a pot of water sitting on
  it, a lantern, a Victorinox Swiss Army knife, a Bic lighter, a can of Heinz
  baked beans, a bag of marshmallows, a Hershey's chocolate bar, a box of
  graham crackers, a Nalgene bottle of water, a roll of toilet paper and a
  trail map.
requests:
  - text: How am I supposed to open these beans?
    kind: use
    targets: [knife-1]
    why: A Swiss Army knife has a can opener on it.
  - text: It's getting dark, I can barely see my plate.
    kind: need
    targets: [lantern-1]
  - text: What've we got to eat?
    kind: category
    targets: [can-1, bag-1, bar-1, box-1]
  - text: Toss me the Hershey's.
    kind: brand
    targets: [bar-1]
  - text: Marshmallows or crackers, I just want to start on the s'mores.
    kind: alternative
    targets: [bag-1, box-1]
  - text: Food, but not the beans. I'm sick of them.
    kind: negation
    targets: [bag-1, bar-1, box-1]
  - text: The pot on the stove, bring it over, carefully.
    kind: reference
    targets: [pot-1]
  - text: Anything that makes a flame?
    kind: property
    targets: [lighter-1, stove-1]
    why: The lighter and the camp stove both make a flame; the lantern's type isn't given.
objects:
  - id: stove-1
    category: camp stove
    position: [-0.4, 0.45, 0.05]
  - id: pot-1
    category: pot
    contents: water
    position: [-0.4, 0.45, 0.15]
    rests_on: stove-1
  - id: lantern-1
    category: lantern
    position: [0.0, 0.6, 0.12]
  - id: knife-1
    category: pocket knife
    brand: victorinox
    position: [-0.1, 0.15, 0.01]
  - id: lighter-1
    category: lighter
    brand: bic
    position: [-0.2, 0.2, 0.01]
  - id: can-1
    category: can
    brand: heinz
    contents: baked beans
    position: [-0.15, 0.35, 0.06]
  - id: bag-1
    category: bag
    contents: marshmallows
    position: [0.15, 0.35, 0.05]
  - id: bar-1
    category: chocolate bar
    brand: hershey's
    position: [0.25, 0.25, 0.005]
  - id: box-1
    category: box
    contents: graham crackers
    position: [0.3, 0.4, 0.04]
  - id: bottle-1
    category: bottle
    brand: nalgene
    contents: water
    position: [0.45, 0.3, 0.1]
  - id: roll-1
    category: toilet paper
    position: [0.55, 0.5, 0.05]
  - id: map-1
    category: map
    kind: trail map
    position: [0.1, 0.1, 0.002]
