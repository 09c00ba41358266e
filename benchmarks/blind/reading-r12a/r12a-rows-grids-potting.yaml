name: r12a-rows-grids-potting
batch: "reading-r12a"
style: "rows-grids"
description: >
  On the potting bench there's a seed tray with little pots in it, three rows
  of four. The nearest row is all tomato seedlings and the middle row is
  peppers. The back row is lettuce, except the last pot on the right, which is
  still empty. The second pepper from the left has fallen over.
requests:
  - text: a tomato seedling
    targets: [pot-1, pot-2, pot-3, pot-4]
  - text: the empty pot
    targets: [pot-12]
  - text: the pepper that fell over
    targets: [pot-6]
  - text: one of the lettuces
    targets: [pot-9, pot-10, pot-11]
  - text: the front left pot
    targets: [pot-1]
  - text: the seed tray
    targets: [tray-1]
objects:
  - id: tray-1
    category: seed tray
    position: [0.0, 0.4, 0.03]
  - id: pot-1
    category: pot
    position: [-0.12, 0.32, 0.05]
    in: tray-1
    contents: tomato seedling
  - id: pot-2
    category: pot
    position: [-0.04, 0.32, 0.05]
    in: tray-1
    contents: tomato seedling
  - id: pot-3
    category: pot
    position: [0.04, 0.32, 0.05]
    in: tray-1
    contents: tomato seedling
  - id: pot-4
    category: pot
    position: [0.12, 0.32, 0.05]
    in: tray-1
    contents: tomato seedling
  - id: pot-5
    category: pot
    position: [-0.12, 0.4, 0.05]
    in: tray-1
    contents: pepper seedling
  - id: pot-6
    category: pot
    position: [-0.04, 0.4, 0.05]
    in: tray-1
    contents: pepper seedling
    state: fallen over
  - id: pot-7
    category: pot
    position: [0.04, 0.4, 0.05]
    in: tray-1
    contents: pepper seedling
  - id: pot-8
    category: pot
    position: [0.12, 0.4, 0.05]
    in: tray-1
    contents: pepper seedling
  - id: pot-9
    category: pot
    position: [-0.12, 0.48, 0.05]
    in: tray-1
    contents: lettuce seedling
  - id: pot-10
    category: pot
    position: [-0.04, 0.48, 0.05]
    in: tray-1
    contents: lettuce seedling
  - id: pot-11
    category: pot
    position: [0.04, 0.48, 0.05]
    in: tray-1
    contents: lettuce seedling
  - id: pot-12
    category: pot
    position: [0.12, 0.48, 0.05]
    in: tray-1
    state: empty
