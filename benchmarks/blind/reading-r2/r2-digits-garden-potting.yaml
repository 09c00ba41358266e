name: "r2-digits-garden-potting"
batch: "reading-r2"
style: "digits"
description: "On the garden table there's 1 watering can, a pair of secateurs, 3 plant pots in a row (the two on the left empty, the right one with a tomato plant in it), a couple of bags of soil behind the pots, and one ball of string."
requests:
  - text: "an empty pot"
    targets: ["pot-1", "pot-2"]
  - text: "the tomato plant"
    targets: ["plant-1"]
  - text: "a bag of soil"
    targets: ["bag-1", "bag-2"]
  - text: "something to cut stems with"
    targets: ["secateurs-1"]
objects:
  - id: "can-1"
    category: "watering can"
    position: [-0.45, 0.4, 0.12]
  - id: "secateurs-1"
    category: "secateurs"
    position: [0.4, 0.2, 0.01]
  - id: "pot-1"
    category: "pot"
    position: [-0.15, 0.3, 0.06]
    state: "empty"
  - id: "pot-2"
    category: "pot"
    position: [0.0, 0.3, 0.06]
    state: "empty"
  - id: "pot-3"
    category: "pot"
    position: [0.15, 0.3, 0.06]
  - id: "plant-1"
    category: "tomato plant"
    position: [0.15, 0.3, 0.15]
    in: "pot-3"
  - id: "bag-1"
    category: "bag"
    position: [-0.08, 0.6, 0.1]
    contents: "soil"
  - id: "bag-2"
    category: "bag"
    position: [0.12, 0.6, 0.1]
    contents: "soil"
  - id: "string-1"
    category: "ball of string"
    position: [0.4, 0.45, 0.03]
