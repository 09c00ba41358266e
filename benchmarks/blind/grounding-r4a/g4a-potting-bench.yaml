name: g4a-potting-bench
batch: "grounding-r4a"
description: >
  A potting bench with a watering can full of water, a trowel, a pair of
  pruning shears, a bag of Miracle-Gro potting soil, a pair of gardening
  gloves, a spray bottle of neem oil, three small terracotta pots (two empty
  and one with a basil seedling in it), a packet of tomato seeds and a ball of
  twine.
requests:
  - text: this basil is looking droopy and bone dry
    kind: need
    targets: [can-1]
  - text: something I can dig a little hole with
    kind: use
    targets: [trowel-1]
  - text: a pot, not the one with the basil in
    kind: negation
    targets: [pot-1, pot-2]
  - text: bring me the plant
    kind: category
    targets: [seedling-1]
  - text: anything made of clay?
    kind: property
    targets: [pot-1, pot-2, pot-3]
    why: terracotta is fired clay
  - text: open up the Miracle-Gro, would you
    kind: brand
    targets: [bag-1]
  - text: seeds for something other than tomatoes
    kind: combined
    targets: []
    why: the only seeds are tomato seeds
  - text: twine or a bit of wire, I need to tie the tomato to its stake
    kind: alternative
    targets: [twine-1]
    why: there is no wire, only twine
objects:
  - id: can-1
    category: watering can
    contents: water
    position: [-0.50, 0.40, 0.15]
  - id: trowel-1
    category: trowel
    position: [-0.30, 0.12, 0.02]
  - id: pruners-1
    category: pruning shears
    position: [-0.20, 0.10, 0.02]
  - id: bag-1
    category: bag
    brand: miracle-gro
    contents: potting soil
    position: [0.45, 0.45, 0.15]
  - id: gloves-1
    category: gardening gloves
    position: [0.00, 0.10, 0.01]
  - id: bottle-1
    category: spray bottle
    contents: neem oil
    position: [0.30, 0.30, 0.10]
  - id: pot-1
    category: pot
    material: terracotta
    state: empty
    position: [-0.10, 0.35, 0.05]
  - id: pot-2
    category: pot
    material: terracotta
    state: empty
    position: [0.00, 0.35, 0.05]
  - id: pot-3
    category: pot
    material: terracotta
    position: [0.10, 0.35, 0.05]
  - id: seedling-1
    category: seedling
    kind: basil
    in: pot-3
    position: [0.10, 0.35, 0.10]
  - id: packet-1
    category: seed packet
    contents: tomato seeds
    position: [0.20, 0.12, 0.01]
  - id: twine-1
    category: twine
    position: [0.35, 0.12, 0.04]
