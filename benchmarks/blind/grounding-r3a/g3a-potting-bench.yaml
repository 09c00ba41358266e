name: "g3a-potting-bench"
batch: "grounding-r3a"
description: >
  A garden potting bench with a trowel, a pair of pruning shears, green
  gardening gloves, a watering can full of water, a bag of Miracle-Gro potting
  soil, an empty terracotta flower pot, a plastic flower pot filled with soil,
  a packet of tomato seeds, a packet of basil seeds, a ball of garden twine and
  a spray bottle of water for misting.
requests:
  - text: "something to dig with, please"
    kind: "use"
    targets: ["trowel-1"]
  - text: "I want the empty pot, the clay one"
    kind: "combined"
    targets: ["pot-1"]
    why: "terracotta is fired clay; it is also the only empty pot"
  - text: "pass me the herb seeds"
    kind: "category"
    targets: ["seeds-2"]
    why: "basil is a herb, tomato is not"
  - text: "tomato seeds or the basil, whichever, I'll plant both eventually"
    kind: "alternative"
    targets: ["seeds-1", "seeds-2"]
  - text: "these seedlings look really thirsty"
    kind: "need"
    targets: ["wateringcan-1", "spray-1"]
  - text: "hand us the miracle gro"
    kind: "brand"
    targets: ["soil-1"]
objects:
  - id: "trowel-1"
    category: "trowel"
    position: [-0.45, 0.2, 0.02]
  - id: "pruners-1"
    category: "pruning shears"
    position: [-0.3, 0.15, 0.015]
  - id: "gloves-1"
    category: "gardening gloves"
    color: "green"
    position: [-0.15, 0.2, 0.01]
  - id: "wateringcan-1"
    category: "watering can"
    contents: "water"
    position: [0.5, 0.5, 0.15]
  - id: "soil-1"
    category: "bag"
    brand: "miracle-gro"
    contents: "potting soil"
    position: [-0.4, 0.55, 0.15]
  - id: "pot-1"
    category: "flower pot"
    material: "terracotta"
    state: "empty"
    position: [0.0, 0.45, 0.07]
  - id: "pot-2"
    category: "flower pot"
    material: "plastic"
    contents: "soil"
    position: [0.15, 0.5, 0.07]
  - id: "seeds-1"
    category: "seed packet"
    kind: "tomato"
    position: [0.1, 0.15, 0.005]
  - id: "seeds-2"
    category: "seed packet"
    kind: "basil"
    position: [0.2, 0.15, 0.005]
  - id: "twine-1"
    category: "twine"
    position: [0.3, 0.25, 0.03]
  - id: "spray-1"
    category: "spray bottle"
    contents: "water"
    position: [0.4, 0.3, 0.1]
