name: "r3b-rows-grids-potting-bench"
style: "rows-grids"
batch: "reading-r3b"
description: >
  On the potting bench there are two rows of pots. The front row has five
  terracotta pots: the first three have basil in them and the rest have mint.
  The back row is four black plastic pots, all empty. A trowel lies just to the
  right of the front row.
requests:
  - text: "a pot of mint"
    targets: ["pot-4", "pot-5"]
  - text: "the third pot in the front row"
    targets: ["pot-3"]
  - text: "an empty pot"
    targets: ["pot-6", "pot-7", "pot-8", "pot-9"]
  - text: "the trowel"
    targets: ["trowel-1"]
  - text: "the basil on the far left"
    targets: ["pot-1"]
objects:
  - id: "pot-1"
    category: "pot"
    position: [-0.3, 0.25, 0.06]
    material: "terracotta"
    contents: "basil"
  - id: "pot-2"
    category: "pot"
    position: [-0.15, 0.25, 0.06]
    material: "terracotta"
    contents: "basil"
  - id: "pot-3"
    category: "pot"
    position: [0.0, 0.25, 0.06]
    material: "terracotta"
    contents: "basil"
  - id: "pot-4"
    category: "pot"
    position: [0.15, 0.25, 0.06]
    material: "terracotta"
    contents: "mint"
  - id: "pot-5"
    category: "pot"
    position: [0.3, 0.25, 0.06]
    material: "terracotta"
    contents: "mint"
  - id: "pot-6"
    category: "pot"
    position: [-0.225, 0.45, 0.06]
    material: "plastic"
    color: "black"
    state: "empty"
  - id: "pot-7"
    category: "pot"
    position: [-0.075, 0.45, 0.06]
    material: "plastic"
    color: "black"
    state: "empty"
  - id: "pot-8"
    category: "pot"
    position: [0.075, 0.45, 0.06]
    material: "plastic"
    color: "black"
    state: "empty"
  - id: "pot-9"
    category: "pot"
    position: [0.225, 0.45, 0.06]
    material: "plastic"
    color: "black"
    state: "empty"
  - id: "trowel-1"
    category: "trowel"
    position: [0.45, 0.25, 0.02]
