name: g13b-campsite-table
batch: "grounding-r13b"
description: >
  A folding table at the campsite holds a Coleman lantern, a box of Diamond
  matches, a bag of Jet-Puffed marshmallows, a Hershey's chocolate bar, a box
  of graham crackers, a Victorinox Swiss Army knife, a metal pot of water that
  was just boiled, an empty tin mug, a can of Bush's baked beans, a can opener,
  a roll of toilet paper, and a trail map.
requests:
  - text: "Who's up for s'mores?"
    kind: need
    targets: [bag-1, chocolate-1, box-2]
    why: "Marshmallows, chocolate and graham crackers are all s'mores makings."
  - text: "What can I open the beans with?"
    kind: use
    targets: [opener-1, knife-1]
    why: "A Swiss Army knife has a can opener on it."
  - text: "Anything hot I should keep the kids away from?"
    kind: property
    targets: [pot-1]
  - text: "Hand me the Hershey's."
    kind: brand
    targets: [chocolate-1]
  - text: "Something sweet that isn't chocolate."
    kind: negation
    targets: [bag-1, box-2]
  - text: "Matches or a lighter, whatever we've got."
    kind: alternative
    targets: [box-1]
  - text: "An empty metal container I can drink out of."
    kind: combined
    targets: [mug-1]
  - text: "Pass me the thing I just boiled the water in."
    kind: reference
    targets: [pot-1]
objects:
  - id: lantern-1
    category: lantern
    brand: coleman
    position: [-0.50, 0.50, 0.15]
  - id: box-1
    category: box
    brand: diamond
    contents: matches
    position: [-0.40, 0.20, 0.01]
  - id: bag-1
    category: bag
    brand: jet-puffed
    contents: marshmallows
    position: [-0.25, 0.35, 0.05]
  - id: chocolate-1
    category: chocolate bar
    brand: "hershey's"
    position: [-0.15, 0.15, 0.01]
  - id: box-2
    category: box
    contents: graham crackers
    position: [-0.05, 0.30, 0.04]
  - id: knife-1
    category: pocketknife
    brand: victorinox
    kind: swiss army knife
    position: [0.05, 0.10, 0.01]
  - id: pot-1
    category: pot
    material: metal
    contents: water
    state: hot
    position: [0.25, 0.45, 0.08]
  - id: mug-1
    category: mug
    material: tin
    state: empty
    position: [0.30, 0.20, 0.05]
  - id: can-1
    category: can
    brand: "bush's"
    contents: baked beans
    position: [0.40, 0.30, 0.06]
  - id: opener-1
    category: can opener
    position: [0.45, 0.12, 0.01]
  - id: tp-1
    category: toilet paper
    position: [0.55, 0.40, 0.06]
  - id: map-1
    category: map
    kind: trail map
    position: [0.10, 0.55, 0.005]
