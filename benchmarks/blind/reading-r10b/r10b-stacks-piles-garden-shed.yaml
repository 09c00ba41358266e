name: r10b-stacks-piles-garden-shed
batch: "reading-r10b"
style: "stacks-piles"
description: >
  Potting bench in the shed. Five terracotta pots nested into one tower,
  biggest at the bottom and smallest at the top. Beside it three bricks piled
  up, and the top brick is broken in half. Two black seed trays stacked at
  the back, the lower one empty and the upper one full of soil. Far right, a
  bag of compost lying flat with the trowel on top of it.
requests:
  - text: the smallest pot
    targets: [pot-5]
  - text: the biggest pot
    targets: [pot-1]
  - text: a brick
    targets: [brick-1, brick-2, brick-3]
  - text: the broken brick
    targets: [brick-3]
  - text: the trowel
    targets: [trowel-1]
  - text: the empty seed tray
    targets: [tray-1]
  - text: the compost
    targets: [bag-1]
objects:
  - id: pot-1
    category: pot
    position: [-0.35, 0.4, 0.07]
    material: terracotta
    size: 5
  - id: pot-2
    category: pot
    position: [-0.35, 0.4, 0.1]
    rests_on: pot-1
    material: terracotta
    size: 4
  - id: pot-3
    category: pot
    position: [-0.35, 0.4, 0.13]
    rests_on: pot-2
    material: terracotta
    size: 3
  - id: pot-4
    category: pot
    position: [-0.35, 0.4, 0.16]
    rests_on: pot-3
    material: terracotta
    size: 2
  - id: pot-5
    category: pot
    position: [-0.35, 0.4, 0.19]
    rests_on: pot-4
    material: terracotta
    size: 1
  - id: brick-1
    category: brick
    position: [-0.1, 0.4, 0.035]
  - id: brick-2
    category: brick
    position: [-0.1, 0.4, 0.105]
    rests_on: brick-1
  - id: brick-3
    category: brick
    position: [-0.1, 0.4, 0.175]
    rests_on: brick-2
    state: broken
  - id: tray-1
    category: seed tray
    position: [0.1, 0.75, 0.03]
    color: black
    state: empty
  - id: tray-2
    category: seed tray
    position: [0.1, 0.75, 0.08]
    rests_on: tray-1
    color: black
    contents: soil
  - id: bag-1
    category: bag
    position: [0.4, 0.4, 0.06]
    contents: compost
  - id: trowel-1
    category: trowel
    position: [0.4, 0.4, 0.13]
    rests_on: bag-1
