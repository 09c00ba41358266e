name: "r2-terse-garden-pots"
batch: "reading-r2"
style: "terse-list"
description: "garden table - green watering can far left; three terracotta pots of basil in a line across the middle; trowel in front of the pots; bag of compost, back right; secateurs near front right."
requests:
  - text: "a pot of basil"
    targets: ["pot-1", "pot-2", "pot-3"]
  - text: "the middle pot"
    targets: ["pot-2"]
  - text: "something to dig with"
    targets: ["trowel-1"]
  - text: "the garden hose"
    targets: []
objects:
  - id: "can-1"
    category: "watering can"
    position: [-0.45, 0.4, 0.12]
    color: "green"
  - id: "pot-1"
    category: "pot"
    position: [-0.12, 0.45, 0.06]
    material: "terracotta"
    contents: "basil"
  - id: "pot-2"
    category: "pot"
    position: [0.0, 0.45, 0.06]
    material: "terracotta"
    contents: "basil"
  - id: "pot-3"
    category: "pot"
    position: [0.12, 0.45, 0.06]
    material: "terracotta"
    contents: "basil"
  - id: "trowel-1"
    category: "trowel"
    position: [0.0, 0.28, 0.015]
  - id: "bag-1"
    category: "bag"
    position: [0.42, 0.72, 0.1]
    contents: "compost"
  - id: "secateurs-1"
    category: "secateurs"
    position: [0.35, 0.15, 0.01]
