name: g12b-camping-table
batch: "grounding-r12b"
description: >
  A folding table at a campsite. On it are a Coleman lantern, a headlamp, a
  Swiss Army knife, a box of matches, a lighter, a bag of marshmallows, a pack
  of Hershey's chocolate bars, a box of graham crackers, a tin mug of hot
  cocoa, a Nalgene bottle of water, a can of bear spray, a roll of toilet paper
  and a folded trail map.
requests:
  - text: what can I get the campfire going with?
    kind: use
    targets: [box-1, lighter-1]
  - text: got any food? I'm starving
    kind: category
    targets: [bag-1, pack-1, box-2]
  - text: a light I can wear so my hands are free
    kind: combined
    targets: [headlamp-1]
  - text: nature calls, I'm heading into the trees for a minute
    kind: need
    targets: [roll-1]
  - text: toss me the OFF! spray, the bugs are bad
    kind: brand
    targets: []
    why: there's only bear spray, no OFF! or insect repellent
  - text: something warm to wrap my hands around
    kind: property
    targets: [mug-1]
  - text: a drink that isn't hot
    kind: negation
    targets: [bottle-1]
  - text: we'll need that to find our way back to the trailhead tomorrow - pass it over
    kind: reference
    targets: [map-1]
    why: the trail map is what you find the way back with
objects:
  - {id: lantern-1, category: lantern, brand: coleman, position: [-0.50, 0.45, 0.12]}
  - {id: headlamp-1, category: headlamp, position: [-0.35, 0.20, 0.02]}
  - {id: knife-1, category: pocket knife, brand: swiss army, position: [-0.22, 0.15, 0.01]}
  - {id: box-1, category: matches, position: [-0.12, 0.18, 0.01]}
  - {id: lighter-1, category: lighter, position: [-0.05, 0.15, 0.01]}
  - {id: bag-1, category: bag, contents: marshmallows, position: [0.08, 0.40, 0.05]}
  - {id: pack-1, category: chocolate bar, brand: hershey's, position: [0.20, 0.38, 0.01]}
  - {id: box-2, category: box, contents: graham crackers, position: [0.30, 0.42, 0.04]}
  - {id: mug-1, category: mug, material: tin, contents: hot cocoa, state: hot, position: [0.15, 0.18, 0.04]}
  - {id: bottle-1, category: bottle, brand: nalgene, contents: water, position: [0.42, 0.25, 0.10]}
  - {id: can-1, category: bear spray, position: [0.55, 0.45, 0.09]}
  - {id: roll-1, category: toilet paper, position: [0.55, 0.15, 0.05]}
  - {id: map-1, category: map, state: folded, position: [-0.20, 0.45, 0.00]}
