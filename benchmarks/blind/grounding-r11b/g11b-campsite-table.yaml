name: g11b-campsite-table
batch: "grounding-r11b"
description: >
  A campsite picnic table with a camp stove, a small pot of water sitting on
  the stove, a Bic lighter, a box of matches, an unopened can of Bush's baked
  beans, a can opener, a bag of Jet-Puffed marshmallows, a Hershey's chocolate
  bar, a box of Honey Maid graham crackers, a headlamp, a Nalgene bottle of
  water, and an empty enamel mug.
requests:
  - text: "What can I light the stove with?"
    kind: use
    targets: [lighter-1, box-1]
  - text: "Chocolate or marshmallows, we're doing s'mores."
    kind: alternative
    targets: [bar-1, bag-1]
  - text: "I want something sweet."
    kind: property
    targets: [bag-1, bar-1, box-2]
    why: "Marshmallows, chocolate and graham crackers; the beans are savoury."
  - text: "I can barely see, it's getting so dark."
    kind: need
    targets: [headlamp-1]
  - text: "Take that pot off the stove for me?"
    kind: reference
    targets: [pot-1]
  - text: "Is there anything to eat?"
    kind: category
    targets: [can-1, bag-1, bar-1, box-2]
  - text: "Something to eat that isn't sweet."
    kind: negation
    targets: [can-1]
    why: "Everything else edible here is sweet."
  - text: "Something empty and metal I can pour my coffee into."
    kind: combined
    targets: [mug-1]
    why: "The enamel mug is empty; the pot has water in it."
objects:
  - id: stove-1
    category: camp stove
    position: [-0.30, 0.40, 0.05]
  - id: pot-1
    category: pot
    contents: water
    size: 1
    position: [-0.30, 0.40, 0.15]
    rests_on: stove-1
  - id: lighter-1
    category: lighter
    brand: "bic"
    position: [-0.10, 0.20, 0.01]
  - id: box-1
    category: box
    contents: matches
    position: [-0.05, 0.25, 0.01]
  - id: can-1
    category: can
    brand: "bush's"
    contents: baked beans
    state: unopened
    position: [0.10, 0.40, 0.06]
  - id: opener-1
    category: can opener
    position: [0.15, 0.30, 0.01]
  - id: bag-1
    category: bag
    brand: "jet-puffed"
    contents: marshmallows
    position: [0.30, 0.35, 0.06]
  - id: bar-1
    category: chocolate bar
    brand: "hershey's"
    position: [0.25, 0.15, 0.01]
  - id: box-2
    category: box
    brand: "honey maid"
    contents: graham crackers
    position: [0.40, 0.40, 0.10]
  - id: headlamp-1
    category: headlamp
    position: [-0.40, 0.12, 0.03]
  - id: bottle-1
    category: bottle
    brand: "nalgene"
    contents: water
    position: [0.45, 0.15, 0.10]
  - id: mug-1
    category: mug
    material: enamel
    state: empty
    position: [0.05, 0.12, 0.04]
