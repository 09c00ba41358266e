name: r6a-rows-grids-seedlings
batch: "reading-r6a"
style: "rows-grids"
description: >
  Potting bench in the greenhouse. Twelve little pots in a grid, three rows of four. The front row
  is tomatoes, the middle row peppers, the back row basil. The second one from the left in the
  front row never came up, it's just soil. Trowel's lying at the right end of the front row.
requests:
  - text: "one of the basil pots"
    targets: [pot-b1, pot-b2, pot-b3, pot-b4]
  - text: "the one that didn't come up"
    targets: [pot-f2]
  - text: "the pepper at the left end of the middle row"
    targets: [pot-m1]
  - text: "the back right pot"
    targets: [pot-b4]
  - text: "a tomato plant"
    targets: [pot-f1, pot-f3, pot-f4]
  - text: "the trowel"
    targets: [trowel-1]
objects:
  - id: pot-f1
    category: pot
    size: little
    position: [-0.3, 0.2, 0.04]
    plant: tomato
  - id: pot-f2
    category: pot
    size: little
    position: [-0.1, 0.2, 0.04]
    state: never came up
    contents: soil
  - id: pot-f3
    category: pot
    size: little
    position: [0.1, 0.2, 0.04]
    plant: tomato
  - id: pot-f4
    category: pot
    size: little
    position: [0.3, 0.2, 0.04]
    plant: tomato
  - id: pot-m1
    category: pot
    size: little
    position: [-0.3, 0.35, 0.04]
    plant: pepper
  - id: pot-m2
    category: pot
    size: little
    position: [-0.1, 0.35, 0.04]
    plant: pepper
  - id: pot-m3
    category: pot
    size: little
    position: [0.1, 0.35, 0.04]
    plant: pepper
  - id: pot-m4
    category: pot
    size: little
    position: [0.3, 0.35, 0.04]
    plant: pepper
  - id: pot-b1
    category: pot
    size: little
    position: [-0.3, 0.5, 0.04]
    plant: basil
  - id: pot-b2
    category: pot
    size: little
    position: [-0.1, 0.5, 0.04]
    plant: basil
  - id: pot-b3
    category: pot
    size: little
    position: [0.1, 0.5, 0.04]
    plant: basil
  - id: pot-b4
    category: pot
    size: little
    position: [0.3, 0.5, 0.04]
    plant: basil
  - id: trowel-1
    category: trowel
    position: [0.5, 0.2, 0.02]
