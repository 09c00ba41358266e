name: g14b-camping-table
batch: "grounding-r14b"
description: >
  A folding camping table with a propane camp stove and a pot of boiling water
  sitting on the stove, a box of matches, a Zippo lighter, a headlamp, a Swiss
  Army knife, a can of baked beans, a bag of marshmallows, an empty metal mug,
  a bottle of Dr. Bronner's soap, and a trail map.
requests:
  - text: "What have we got to get the stove going?"
    kind: use
    targets: [matches-1, lighter-1]
  - text: "Pass me the Zippo."
    kind: brand
    targets: [lighter-1]
  - text: "It's getting dark and I still have to go find firewood."
    kind: need
    targets: [headlamp-1]
  - text: "Careful, pass me the thing that's boiling."
    kind: property
    targets: [pot-1]
  - text: "A way to light the stove that isn't the Zippo."
    kind: negation
    targets: [matches-1]
  - text: "I need to get this can of beans open."
    kind: use
    targets: [knife-1]
    why: "A Swiss Army knife has a can opener."
  - text: "Some food, please."
    kind: category
    targets: [can-1, bag-1]
  - text: "Hand me what I was reading earlier to find the trail."
    kind: reference
    targets: [map-1]
objects:
  - id: stove-1
    category: camp stove
    fuel: propane
    position: [-0.35, 0.45, 0.05]
  - id: pot-1
    category: pot
    contents: boiling water
    state: hot
    rests_on: stove-1
    position: [-0.35, 0.45, 0.16]
  - id: matches-1
    category: matchbox
    position: [-0.15, 0.20, 0.01]
  - id: lighter-1
    category: lighter
    brand: zippo
    position: [-0.08, 0.20, 0.02]
  - id: headlamp-1
    category: headlamp
    position: [0.02, 0.25, 0.03]
  - id: knife-1
    category: pocket knife
    brand: swiss army
    position: [0.10, 0.18, 0.01]
  - id: can-1
    category: can
    contents: baked beans
    position: [0.20, 0.40, 0.06]
  - id: bag-1
    category: bag
    contents: marshmallows
    position: [0.30, 0.35, 0.05]
  - id: mug-1
    category: mug
    material: metal
    state: empty
    position: [0.38, 0.22, 0.05]
  - id: bottle-1
    category: bottle
    brand: dr. bronner's
    contents: soap
    position: [0.48, 0.45, 0.10]
  - id: map-1
    category: map
    kind: trail map
    position: [0.00, 0.50, 0.01]
