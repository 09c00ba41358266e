name: "g2-potting-bench"
batch: "grounding-r2"
description: "A garden potting bench with a small empty terracotta pot and a large terracotta pot holding a tomato seedling. Behind them stand a green plastic watering can, full, and a bag of Miracle-Gro potting soil. Up front lie a trowel, pruning shears, a pair of gardening gloves caked in mud, and a packet of carrot seeds; an empty spray bottle is on the right."
requests:
  - text: "something to dig a little hole with"
    kind: "use"
    targets: ["trowel-1"]
  - text: "a pot that doesn't have a plant in it"
    kind: "negation"
    targets: ["pot-small"]
  - text: "I need something to water the tomatoes with"
    kind: "use"
    targets: ["can-1"]
    why: "the spray bottle is empty"
  - text: "the Miracle-Gro, please"
    kind: "brand"
    targets: ["soil-1"]
  - text: "those need a good wash, they're filthy - pass them here"
    kind: "reference"
    targets: ["gloves-1"]
objects:
  - id: "pot-small"
    category: "pot"
    position: [-0.45, 0.3, 0.06]
    material: "terracotta"
    size: 1
    state: "empty"
  - id: "pot-large"
    category: "pot"
    position: [-0.25, 0.35, 0.1]
    material: "terracotta"
    size: 2
    contents: "tomato seedling"
  - id: "can-1"
    category: "watering can"
    position: [0.0, 0.52, 0.15]
    color: "green"
    material: "plastic"
    state: "full"
    contents: "water"
  - id: "soil-1"
    category: "bag"
    position: [0.3, 0.58, 0.15]
    brand: "miracle-gro"
    contents: "potting soil"
  - id: "trowel-1"
    category: "trowel"
    position: [-0.1, 0.18, 0.02]
  - id: "shears-1"
    category: "pruning shears"
    position: [0.08, 0.2, 0.02]
  - id: "gloves-1"
    category: "gloves"
    position: [0.25, 0.25, 0.02]
    state: "dirty"
    note: "muddy"
  - id: "seeds-1"
    category: "packet"
    position: [0.38, 0.18, 0.005]
    contents: "carrot seeds"
  - id: "spray-1"
    category: "spray bottle"
    position: [0.48, 0.38, 0.1]
    state: "empty"
