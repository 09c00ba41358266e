name: g14b-potting-bench
batch: "grounding-r14b"
description: >
  A potting bench with a trowel, a pair of pruning shears, a watering can full
  of water, a bag of Miracle-Gro potting soil, a terracotta pot with a basil
  plant growing in it, an empty plastic pot, a packet of tomato seeds, a pair of
  gardening gloves, a spray bottle of neem oil, and a ball of twine.
requests:
  - text: "I need to tie the tomato plant to its stake. What can I use?"
    kind: use
    targets: [twine-1]
  - text: "The basil's looking awfully droopy."
    kind: need
    targets: [watering-can-1]
  - text: "Where's the Miracle-Gro?"
    kind: brand
    targets: [bag-1]
  - text: "A pot that doesn't have anything planted in it yet."
    kind: negation
    targets: [pot-2]
  - text: "Pass me whatever's made of clay."
    kind: property
    targets: [pot-1]
    why: "Terracotta is fired clay."
  - text: "Where did I leave the thing I was digging with a minute ago?"
    kind: reference
    targets: [trowel-1]
  - text: "Is there an herb on there? Bring it over."
    kind: category
    targets: [basil-1]
  - text: "Something sharp that isn't for digging."
    kind: combined
    targets: [shears-1]
objects:
  - id: trowel-1
    category: trowel
    position: [-0.45, 0.20, 0.02]
  - id: shears-1
    category: pruning shears
    position: [-0.35, 0.18, 0.01]
  - id: watering-can-1
    category: watering can
    contents: water
    position: [-0.25, 0.50, 0.15]
  - id: bag-1
    category: bag
    brand: miracle-gro
    contents: potting soil
    position: [-0.05, 0.55, 0.15]
  - id: pot-1
    category: pot
    material: terracotta
    position: [0.10, 0.40, 0.07]
  - id: basil-1
    category: plant
    kind: basil
    in: pot-1
    position: [0.10, 0.40, 0.20]
  - id: pot-2
    category: pot
    material: plastic
    state: empty
    position: [0.22, 0.40, 0.06]
  - id: packet-1
    category: packet
    contents: tomato seeds
    position: [0.30, 0.20, 0.01]
  - id: gloves-1
    category: gloves
    kind: gardening gloves
    position: [0.38, 0.22, 0.01]
  - id: spray-bottle-1
    category: spray bottle
    contents: neem oil
    position: [0.45, 0.45, 0.10]
  - id: twine-1
    category: twine
    position: [0.50, 0.20, 0.03]
