name: "r3a-rows-grids-seedlings"
style: "rows-grids"
batch: "reading-r3a"
description: >
  Potting bench: six flower pots in two rows of three. The front row pots are
  red plastic, the back row are plain terracotta. Every pot in the back row has
  a seedling in it except the middle one. There's a trowel to the right of the
  front row.
requests:
  - text: "a red pot"
    targets: ["pot-f1", "pot-f2", "pot-f3"]
  - text: "the back pot with nothing in it"
    targets: ["pot-b2"]
  - text: "a seedling"
    targets: ["seedling-1", "seedling-2"]
  - text: "the middle pot in the front row"
    targets: ["pot-f2"]
  - text: "the trowel"
    targets: ["trowel-1"]
objects:
  - id: "pot-f1"
    category: "pot"
    position: [-0.200, 0.250, 0.060]
    color: "red"
    material: "plastic"
  - id: "pot-f2"
    category: "pot"
    position: [0.000, 0.250, 0.060]
    color: "red"
    material: "plastic"
  - id: "pot-f3"
    category: "pot"
    position: [0.200, 0.250, 0.060]
    color: "red"
    material: "plastic"
  - id: "pot-b1"
    category: "pot"
    position: [-0.200, 0.500, 0.060]
    material: "terracotta"
  - id: "pot-b2"
    category: "pot"
    position: [0.000, 0.500, 0.060]
    material: "terracotta"
  - id: "pot-b3"
    category: "pot"
    position: [0.200, 0.500, 0.060]
    material: "terracotta"
  - id: "seedling-1"
    category: "seedling"
    position: [-0.200, 0.500, 0.130]
    in: "pot-b1"
  - id: "seedling-2"
    category: "seedling"
    position: [0.200, 0.500, 0.130]
    in: "pot-b3"
  - id: "trowel-1"
    category: "trowel"
    position: [0.420, 0.250, 0.020]
