name: g7a-camping-table
batch: "grounding-r7a"
description: >
  A folding table at a campsite. There is a Coleman camp stove, which is off,
  next to a fuel canister. A pot of cold water with its lid on sits beside the
  stove. There is also a battery lantern, a Victorinox Swiss Army knife, a Bic
  lighter, a box of matches, a Nalgene bottle of water, a can of baked beans, a
  can opener, a bag of marshmallows, a bottle of bug spray and a trail map.
requests:
  - kind: use
    text: how am I supposed to get into these beans?
    targets: [opener-1, knife-1]
    why: The can opener, or the can opener on the Swiss Army knife.
  - kind: brand
    text: pass me the Nalgene
    targets: [bottle-1]
  - kind: need
    text: it's getting too dark to read the map
    targets: [lantern-1]
  - kind: alternative
    text: a lighter or some matches
    targets: [lighter-1, matches-1]
  - kind: reference
    text: the pot, the one with the lid on, bring it
    targets: [pot-1]
  - kind: property
    text: anything sweet we can toast over the fire?
    targets: [bag-1]
  - kind: negation
    text: something to light the stove with that isn't the Bic
    targets: [matches-1]
  - kind: combined
    text: anything warm to drink that isn't just water?
    targets: []
    why: The stove is off and the only drinks are cold water in the pot and the Nalgene.
objects:
  - id: stove-1
    category: camp stove
    brand: coleman
    state: "off"
    position: [-0.40, 0.50, 0.06]
  - id: canister-1
    category: fuel canister
    position: [-0.55, 0.45, 0.06]
  - id: pot-1
    category: pot
    contents: water
    state: cold
    position: [-0.20, 0.50, 0.07]
  - id: lid-1
    category: lid
    position: [-0.20, 0.50, 0.14]
    rests_on: pot-1
  - id: lantern-1
    category: lantern
    kind: battery
    position: [0.00, 0.60, 0.12]
  - id: knife-1
    category: pocket knife
    brand: victorinox
    kind: swiss army knife
    position: [0.10, 0.15, 0.01]
  - id: lighter-1
    category: lighter
    brand: bic
    position: [0.20, 0.20, 0.01]
  - id: matches-1
    category: box of matches
    position: [0.25, 0.25, 0.01]
  - id: bottle-1
    category: water bottle
    brand: nalgene
    contents: water
    position: [0.40, 0.40, 0.11]
  - id: can-1
    category: can
    contents: baked beans
    position: [-0.05, 0.30, 0.06]
  - id: opener-1
    category: can opener
    position: [0.05, 0.25, 0.01]
  - id: bag-1
    category: bag
    contents: marshmallows
    position: [0.45, 0.20, 0.04]
  - id: bottle-2
    category: bug spray
    position: [0.55, 0.50, 0.08]
  - id: map-1
    category: map
    position: [-0.30, 0.15, 0.00]
