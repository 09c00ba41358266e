name: "r2-rows-seedling-columns"
batch: "reading-r2"
style: "rows-grids"
description: "Seedling pots on the garden table, set out in four columns of five running from front to back. The first column, on the left, is tomato seedlings; the second is peppers; the third, courgettes; and the fourth column is all empty pots. In each column the pot at the back is bigger than the other four. The watering can is off to the right of the pots."
requests:
  - text: "an empty pot"
    targets: ["pot-c4r1", "pot-c4r2", "pot-c4r3", "pot-c4r4", "pot-c4r5"]
  - text: "the big pot of tomato seedlings"
    targets: ["pot-c1r5"]
  - text: "a pot of pepper seedlings"
    targets: ["pot-c2r1", "pot-c2r2", "pot-c2r3", "pot-c2r4", "pot-c2r5"]
  - text: "the watering can"
    targets: ["can-1"]
objects:
  - id: "pot-c1r1"
    category: "pot"
    position: [-0.15, 0.2, 0.04]
    size: 1
    contents: "tomato seedling"
  - id: "pot-c1r2"
    category: "pot"
    position: [-0.15, 0.3, 0.04]
    size: 1
    contents: "tomato seedling"
  - id: "pot-c1r3"
    category: "pot"
    position: [-0.15, 0.4, 0.04]
    size: 1
    contents: "tomato seedling"
  - id: "pot-c1r4"
    category: "pot"
    position: [-0.15, 0.5, 0.04]
    size: 1
    contents: "tomato seedling"
  - id: "pot-c1r5"
    category: "pot"
    position: [-0.15, 0.6, 0.06]
    size: 2
    contents: "tomato seedling"
  - id: "pot-c2r1"
    category: "pot"
    position: [-0.05, 0.2, 0.04]
    size: 1
    contents: "pepper seedling"
  - id: "pot-c2r2"
    category: "pot"
    position: [-0.05, 0.3, 0.04]
    size: 1
    contents: "pepper seedling"
  - id: "pot-c2r3"
    category: "pot"
    position: [-0.05, 0.4, 0.04]
    size: 1
    contents: "pepper seedling"
  - id: "pot-c2r4"
    category: "pot"
    position: [-0.05, 0.5, 0.04]
    size: 1
    contents: "pepper seedling"
  - id: "pot-c2r5"
    category: "pot"
    position: [-0.05, 0.6, 0.06]
    size: 2
    contents: "pepper seedling"
  - id: "pot-c3r1"
    category: "pot"
    position: [0.05, 0.2, 0.04]
    size: 1
    contents: "courgette seedling"
  - id: "pot-c3r2"
    category: "pot"
    position: [0.05, 0.3, 0.04]
    size: 1
    contents: "courgette seedling"
  - id: "pot-c3r3"
    category: "pot"
    position: [0.05, 0.4, 0.04]
    size: 1
    contents: "courgette seedling"
  - id: "pot-c3r4"
    category: "pot"
    position: [0.05, 0.5, 0.04]
    size: 1
    contents: "courgette seedling"
  - id: "pot-c3r5"
    category: "pot"
    position: [0.05, 0.6, 0.06]
    size: 2
    contents: "courgette seedling"
  - id: "pot-c4r1"
    category: "pot"
    position: [0.15, 0.2, 0.04]
    size: 1
    state: "empty"
  - id: "pot-c4r2"
    category: "pot"
    position: [0.15, 0.3, 0.04]
    size: 1
    state: "empty"
  - id: "pot-c4r3"
    category: "pot"
    position: [0.15, 0.4, 0.04]
    size: 1
    state: "empty"
  - id: "pot-c4r4"
    category: "pot"
    position: [0.15, 0.5, 0.04]
    size: 1
    state: "empty"
  - id: "pot-c4r5"
    category: "pot"
    position: [0.15, 0.6, 0.06]
    size: 2
    state: "empty"
  - id: "can-1"
    category: "watering can"
    position: [0.42, 0.4, 0.12]
