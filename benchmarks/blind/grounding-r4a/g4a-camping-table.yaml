name: g4a-camping-table
batch: "grounding-r4a"
description: >
  A folding camp table with a camping stove, a gas canister, a pot of boiling
  water with its lid on, a box of matches, a Bic lighter, a headlamp, a can of
  Bush's baked beans, a bag of marshmallows, a long metal skewer, a tin mug and
  a roll of toilet paper. The matches got rained on and are damp.
requests:
  - text: I need something to scrub the pot out with after
    kind: use
    targets: []
    why: there is no sponge, brush or soap; toilet paper would fall apart
  - text: beans or marshmallows, whatever's quickest
    kind: alternative
    targets: [can-1, bag-1]
  - text: watch out, is anything hot on there?
    kind: property
    targets: [pot-1, stove-1]
    why: the water is boiling, so the pot and the stove under it are both hot
  - text: it's getting dark and I need both hands for the tent
    kind: need
    targets: [headlamp-1]
  - text: where's the Bic got to?
    kind: brand
    targets: [lighter-1]
  - text: take the lid off that and hand it to me, I'll do the tea
    kind: reference
    targets: [pot-1]
  - text: something to make a flame with, but not the matches, they're soaked
    kind: negation
    targets: [lighter-1]
  - text: a long metal thing for roasting marshmallows on
    kind: combined
    targets: [skewer-1]
objects:
  - id: stove-1
    category: camping stove
    position: [-0.30, 0.40, 0.08]
  - id: canister-1
    category: gas canister
    position: [-0.45, 0.45, 0.08]
  - id: pot-1
    category: pot
    contents: water
    state: boiling
    position: [-0.30, 0.40, 0.22]
    rests_on: stove-1
  - id: lid-1
    category: lid
    rests_on: pot-1
    position: [-0.30, 0.40, 0.30]
  - id: box-1
    category: box
    contents: matches
    state: damp
    position: [-0.10, 0.15, 0.01]
  - id: lighter-1
    category: lighter
    brand: bic
    position: [0.00, 0.12, 0.01]
  - id: headlamp-1
    category: headlamp
    position: [0.15, 0.35, 0.03]
  - id: can-1
    category: can
    brand: bush's
    contents: baked beans
    position: [0.25, 0.40, 0.06]
  - id: bag-1
    category: bag
    contents: marshmallows
    position: [0.35, 0.25, 0.05]
  - id: skewer-1
    category: skewer
    material: metal
    position: [0.10, 0.05, 0.01]
  - id: mug-1
    category: mug
    material: tin
    position: [0.45, 0.12, 0.05]
  - id: tp-1
    category: toilet paper
    position: [0.50, 0.45, 0.06]
