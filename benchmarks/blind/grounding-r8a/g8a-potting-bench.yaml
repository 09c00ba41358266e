name: g8a-potting-bench
batch: "grounding-r8a"
description: >
  A potting bench with a bag of Miracle-Gro potting soil, a trowel, a pair of
  pruning shears, a green watering can full of water, a pair of gardening
  gloves, three empty terracotta pots of different sizes, a tray of tomato
  seedlings, a packet of basil seeds, a spray bottle of neem oil, and a ball of
  twine.
requests:
  - text: Something to tie the tomatoes to their stakes?
    kind: use
    targets: [twine-1]
  - text: The biggest of the empty pots.
    kind: combined
    targets: [pot-3]
  - text: The seedlings are drooping. They look thirsty.
    kind: need
    targets: [watering-can-1]
  - text: a pot that isn't terracotta
    kind: negation
    targets: []
    why: all three pots are terracotta
  - text: Hand me the Miracle-Gro.
    kind: brand
    targets: [bag-1]
  - text: Careful, I need something sharp.
    kind: property
    targets: [shears-1]
    why: the pruning shears are the only sharp thing; a trowel isn't
  - text: Grab me some seeds.
    kind: category
    targets: [packet-1]
  - text: Aphids again. Hand me that spray.
    kind: reference
    targets: [bottle-1]
objects:
  - {id: bag-1, category: bag, brand: miracle-gro, contents: potting soil, position: [-0.50, 0.50, 0.15]}
  - {id: trowel-1, category: trowel, position: [-0.30, 0.20, 0.02]}
  - {id: shears-1, category: pruning shears, position: [-0.20, 0.15, 0.02]}
  - {id: watering-can-1, category: watering can, color: green, contents: water, position: [-0.05, 0.55, 0.15]}
  - {id: gloves-1, category: gardening gloves, position: [0.05, 0.15, 0.01]}
  - {id: pot-1, category: pot, material: terracotta, state: empty, size: 1, position: [0.20, 0.45, 0.05]}
  - {id: pot-2, category: pot, material: terracotta, state: empty, size: 2, position: [0.30, 0.45, 0.07]}
  - {id: pot-3, category: pot, material: terracotta, state: empty, size: 3, position: [0.42, 0.45, 0.09]}
  - {id: tray-1, category: tray, contents: tomato seedlings, position: [0.10, 0.35, 0.04]}
  - {id: packet-1, category: seed packet, contents: basil seeds, position: [0.25, 0.20, 0.005]}
  - {id: bottle-1, category: spray bottle, contents: neem oil, position: [0.50, 0.25, 0.10]}
  - {id: twine-1, category: twine, kind: ball, position: [0.55, 0.60, 0.04]}
