name: g11a-potting-bench
batch: "grounding-r11a"
description: >
  A garden potting bench: a trowel, a pair of pruning shears, a watering can
  that's half full, a bag of Miracle-Gro potting soil, three empty
  terracotta pots in a row from small to large (small on the left), a packet
  of basil seeds, a packet of tomato seeds, a pair of gardening gloves, a
  spray bottle of neem oil, and a ball of twine.
requests:
  - text: "I need to tie the tomato plant to its stake."
    kind: use
    targets: [twine-1]
  - text: "Hand me a pot, please."
    kind: category
    targets: [pot-1, pot-2, pot-3]
  - text: "The biggest of the pots, not one of the little ones."
    kind: combined
    targets: [pot-3]
  - text: "The roses are crawling with aphids again."
    kind: need
    targets: [bottle-1]
  - text: "Grab the Miracle-Gro for me."
    kind: brand
    targets: [bag-1]
  - text: "Some seeds, anything but tomatoes."
    kind: negation
    targets: [packet-1]
  - text: "Careful, is any of this sharp?"
    kind: property
    targets: [shears-1]
  - text: "Is the hose around here somewhere?"
    kind: category
    targets: []
    why: There is no hose on the bench; the watering can is not a hose.
objects:
  - id: trowel-1
    category: trowel
    position: [-0.50, 0.25, 0.02]
  - id: shears-1
    category: pruning shears
    position: [-0.38, 0.20, 0.02]
  - id: watering-can-1
    category: watering can
    contents: "water"
    state: "half full"
    position: [-0.45, 0.55, 0.15]
  - id: bag-1
    category: bag
    brand: "miracle-gro"
    contents: "potting soil"
    position: [0.50, 0.60, 0.20]
  - id: pot-1
    category: pot
    material: "terracotta"
    size: 1
    state: "empty"
    position: [-0.15, 0.45, 0.05]
  - id: pot-2
    category: pot
    material: "terracotta"
    size: 2
    state: "empty"
    position: [0.00, 0.45, 0.07]
  - id: pot-3
    category: pot
    material: "terracotta"
    size: 3
    state: "empty"
    position: [0.18, 0.45, 0.10]
  - id: packet-1
    category: seed packet
    contents: "basil seeds"
    position: [-0.10, 0.20, 0.00]
  - id: packet-2
    category: seed packet
    contents: "tomato seeds"
    position: [-0.02, 0.20, 0.00]
  - id: gloves-1
    category: gardening gloves
    position: [0.15, 0.18, 0.01]
  - id: bottle-1
    category: spray bottle
    contents: "neem oil"
    position: [0.30, 0.25, 0.10]
  - id: twine-1
    category: twine
    position: [0.40, 0.20, 0.04]
