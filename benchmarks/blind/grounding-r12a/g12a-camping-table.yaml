name: g12a-camping-table
batch: "grounding-r12a"
description: >
  A folding table at a campsite: a Coleman camp stove with a pot of boiling
  water on it, a lantern, a can of OFF! bug spray, a Swiss Army knife, a box of
  matches, a bag of Jet-Puffed marshmallows, a can of Bush's baked beans, a can
  opener, a water bottle, a trail map, an empty enamel mug and a packet of
  Swiss Miss hot chocolate mix.
requests:
  - text: "is there anything to eat?"
    kind: category
    targets: [marshmallows-1, beans-1]
  - text: "spray me with the OFF, would you"
    kind: brand
    targets: [spray-1]
  - text: "the mosquitoes are eating me alive out here"
    kind: need
    targets: [spray-1]
  - text: "I'm making cocoa, pass the empty one"
    kind: reference
    targets: [mug-1]
  - text: "something to get the beans open"
    kind: use
    targets: [opener-1, knife-1]
    why: A Swiss Army knife has a can opener blade.
  - text: "the lantern or the matches, it's getting dark"
    kind: alternative
    targets: [lantern-1, matches-1]
  - text: "something sweet I don't need hot water for"
    kind: combined
    targets: [marshmallows-1]
    why: The hot chocolate mix needs hot water.
objects:
  - id: stove-1
    category: camp stove
    brand: coleman
    position: [-0.40, 0.45, 0.05]
  - id: pot-1
    category: pot
    contents: water
    state: boiling
    rests_on: stove-1
    position: [-0.40, 0.45, 0.15]
  - id: lantern-1
    category: lantern
    position: [0.45, 0.55, 0.12]
  - id: spray-1
    category: can
    brand: "off!"
    contents: bug spray
    position: [0.30, 0.40, 0.09]
  - id: knife-1
    category: pocket knife
    brand: swiss army
    position: [0.10, 0.12, 0.01]
  - id: matches-1
    category: box
    contents: matches
    position: [0.20, 0.15, 0.01]
  - id: marshmallows-1
    category: bag
    brand: jet-puffed
    contents: marshmallows
    position: [-0.10, 0.30, 0.05]
  - id: beans-1
    category: can
    brand: bush's
    contents: baked beans
    position: [0.00, 0.40, 0.06]
  - id: opener-1
    category: can opener
    position: [0.05, 0.20, 0.01]
  - id: bottle-1
    category: water bottle
    contents: water
    position: [0.50, 0.25, 0.11]
  - id: map-1
    category: map
    kind: trail
    position: [-0.20, 0.12, 0.002]
  - id: mug-1
    category: mug
    material: enamel
    state: empty
    position: [-0.15, 0.55, 0.05]
  - id: cocoa-1
    category: packet
    brand: swiss miss
    contents: hot chocolate mix
    position: [-0.05, 0.55, 0.005]
