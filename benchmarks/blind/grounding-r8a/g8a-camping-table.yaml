name: g8a-camping-table
batch: "grounding-r8a"
description: >
  A folding camp table with a propane camp stove, a dented aluminum pot with
  water in it, a box of matches, a Bic lighter, a can of Bush's baked beans, a
  can opener, a Swiss Army knife, a headlamp, a bag of marshmallows, a bundle
  of roasting sticks, and a roll of toilet paper.
requests:
  - text: It's getting dark and I can't see a thing.
    kind: need
    targets: [headlamp-1]
  - text: Something to get the stove going?
    kind: use
    targets: [box-1, lighter-1]
  - text: Beans or marshmallows, whatever's quicker.
    kind: alternative
    targets: [can-1, bag-1]
  - text: toss me the Bic
    kind: brand
    targets: [lighter-1]
  - text: That dented pot, pass it over.
    kind: reference
    targets: [pot-1]
  - text: Something else that'll open this can? Not the can opener, it's jammed.
    kind: negation
    targets: [knife-1]
    why: a Swiss Army knife has a can opener blade
  - text: something sweet
    kind: property
    targets: [bag-1]
  - text: A tool for opening cans that isn't the Swiss Army knife.
    kind: combined
    targets: [opener-1]
objects:
  - {id: stove-1, category: camp stove, fuel: propane, position: [-0.40, 0.45, 0.08]}
  - {id: pot-1, category: pot, material: aluminum, state: dented, contents: water, position: [-0.20, 0.40, 0.07]}
  - {id: box-1, category: box, contents: matches, position: [-0.05, 0.20, 0.01]}
  - {id: lighter-1, category: lighter, brand: bic, position: [0.02, 0.18, 0.01]}
  - {id: can-1, category: can, brand: bush's, contents: baked beans, position: [0.15, 0.35, 0.06]}
  - {id: opener-1, category: can opener, position: [0.25, 0.20, 0.01]}
  - {id: knife-1, category: pocketknife, brand: swiss army, position: [0.32, 0.15, 0.01]}
  - {id: headlamp-1, category: headlamp, position: [0.40, 0.40, 0.03]}
  - {id: bag-1, category: bag, contents: marshmallows, position: [0.50, 0.30, 0.04]}
  - {id: sticks-1, category: roasting stick, arrangement: bundle, position: [0.00, 0.60, 0.02]}
  - {id: tp-1, category: toilet paper, position: [0.55, 0.60, 0.05]}
