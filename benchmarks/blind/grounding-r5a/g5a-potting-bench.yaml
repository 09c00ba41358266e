name: g5a-potting-bench
batch: "grounding-r5a"
description: >
  The potting bench has a hand trowel, a pair of Fiskars pruning shears, a
  green watering can full of water, a bag of Miracle-Gro potting soil, two
  empty terracotta pots (one small, one large), a plastic pot with a basil
  seedling in it, a pair of gardening gloves, a packet of tomato seeds, a
  packet of basil seeds, a spray bottle of water, and a ball of twine.
requests:
  - text: "Something to dig a little hole with."
    kind: use
    targets: [trowel-1]
  - text: "Where did I leave the Fiskars?"
    kind: brand
    targets: [shears-1]
  - text: "The seedling's looking a bit droopy."
    kind: need
    targets: [can-1, bottle-1]
  - text: "Hand me a gardening tool."
    kind: category
    targets: [trowel-1, shears-1]
    why: The trowel and shears are the tools; gloves, pots and twine are supplies.
  - text: "A pot that hasn't got anything planted in it yet."
    kind: negation
    targets: [pot-1, pot-2]
  - text: "The bigger of the two empty clay pots."
    kind: combined
    targets: [pot-2]
  - text: "Pass me that little plant, pot and all."
    kind: reference
    targets: [pot-3]
  - text: "Hose or sprinkler, whichever's handy."
    kind: alternative
    targets: []
    why: Neither a hose nor a sprinkler is on the bench.
objects:
  - id: trowel-1
    category: trowel
    position: [-0.50, 0.20, 0.02]
  - id: shears-1
    category: pruning shears
    brand: fiskars
    position: [-0.40, 0.15, 0.02]
  - id: can-1
    category: watering can
    color: green
    contents: water
    position: [0.50, 0.50, 0.15]
  - id: bag-1
    category: bag
    brand: miracle-gro
    contents: potting soil
    position: [-0.30, 0.60, 0.15]
  - id: pot-1
    category: pot
    material: terracotta
    state: empty
    size: 1
    position: [0.00, 0.40, 0.05]
  - id: pot-2
    category: pot
    material: terracotta
    state: empty
    size: 2
    position: [0.15, 0.45, 0.08]
  - id: pot-3
    category: pot
    material: plastic
    position: [0.10, 0.25, 0.05]
  - id: seedling-1
    category: basil seedling
    in: pot-3
    position: [0.10, 0.25, 0.10]
  - id: gloves-1
    category: gardening gloves
    position: [-0.20, 0.30, 0.02]
  - id: packet-1
    category: seed packet
    contents: tomato seeds
    position: [0.25, 0.15, 0.005]
  - id: packet-2
    category: seed packet
    contents: basil seeds
    position: [0.30, 0.15, 0.005]
  - id: bottle-1
    category: spray bottle
    contents: water
    position: [0.40, 0.30, 0.10]
  - id: twine-1
    category: twine
    position: [-0.10, 0.55, 0.04]
