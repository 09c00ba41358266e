name: g9a-camping-table
batch: "grounding-r9a"
description: >
  A folding camping table with a gas stove, a dented kettle, a tin mug of hot
  cocoa, a box of matches, a Swiss Army knife, a head torch, a can of Heinz
  baked beans, a packet of marshmallows, a roll of toilet paper, and a can of
  Coleman fuel.
requests:
  - text: I need to get this fire going
    kind: need
    targets: [matches-1, fuel-1]
  - text: something to open the beans with
    kind: use
    targets: [knife-1]
    why: the Swiss Army knife has a can opener
  - text: that mug, is it still warm? pass it over
    kind: reference
    targets: [mug-1]
  - text: any food at all
    kind: category
    targets: [beans-1, marshmallows-1]
  - text: a light, the torch or the matches
    kind: alternative
    targets: [torch-1, matches-1]
  - text: something warm to drink that isn't coffee
    kind: combined
    targets: [mug-1]
  - text: has anyone got a Zippo
    kind: brand
    targets: []
    why: there is no lighter, only matches
objects:
  - {id: stove-1, category: camping stove, kind: gas, position: [-0.40, 0.35, 0.08]}
  - {id: kettle-1, category: kettle, state: dented, rests_on: stove-1, position: [-0.40, 0.35, 0.20]}
  - {id: mug-1, category: mug, material: tin, contents: hot cocoa, state: hot, position: [-0.15, 0.20, 0.05]}
  - {id: matches-1, category: matchbox, position: [-0.05, 0.15, 0.01]}
  - {id: knife-1, category: pocket knife, brand: swiss army, position: [0.05, 0.18, 0.01]}
  - {id: torch-1, category: head torch, position: [0.15, 0.30, 0.03]}
  - {id: beans-1, category: can, brand: heinz, contents: baked beans, position: [0.25, 0.30, 0.06]}
  - {id: marshmallows-1, category: marshmallows, position: [0.35, 0.25, 0.04]}
  - {id: tp-1, category: toilet paper, position: [0.45, 0.40, 0.06]}
  - {id: fuel-1, category: fuel can, brand: coleman, position: [0.55, 0.45, 0.12]}
