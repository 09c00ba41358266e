name: r9a-stacks-piles-shed
batch: "reading-r9a"
style: "stacks-piles"
description: >
  Pile of terracotta pots, the large one at the bottom, medium inside it, a tiny one on top. A second
  stack next to it of plastic seed trays, black ones, five. A ball of twine sits on the top tray.
  Bag of compost leaning on the back.
requests:
  - text: the tiny pot
    targets: [pot-3]
  - text: a seed tray
    targets: [tray-1, tray-2, tray-3, tray-4, tray-5]
  - text: the twine
    targets: [twine-1]
  - text: the large pot
    targets: [pot-1]
  - text: the compost
    targets: [bag-1]
objects:
  - id: pot-1
    category: pot
    position: [-0.25, 0.30, 0.08]
    material: terracotta
    size: 3
  - id: pot-2
    category: pot
    position: [-0.25, 0.30, 0.10]
    rests_on: pot-1
    material: terracotta
    size: 2
  - id: pot-3
    category: pot
    position: [-0.25, 0.30, 0.16]
    rests_on: pot-2
    material: terracotta
    size: 1
  - id: tray-1
    category: seed tray
    position: [0.15, 0.30, 0.02]
    material: plastic
    color: black
  - id: tray-2
    category: seed tray
    position: [0.15, 0.30, 0.03]
    rests_on: tray-1
    material: plastic
    color: black
  - id: tray-3
    category: seed tray
    position: [0.15, 0.30, 0.04]
    rests_on: tray-2
    material: plastic
    color: black
  - id: tray-4
    category: seed tray
    position: [0.15, 0.30, 0.05]
    rests_on: tray-3
    material: plastic
    color: black
  - id: tray-5
    category: seed tray
    position: [0.15, 0.30, 0.06]
    rests_on: tray-4
    material: plastic
    color: black
  - id: twine-1
    category: ball of twine
    position: [0.15, 0.30, 0.10]
    rests_on: tray-5
  - id: bag-1
    category: bag
    position: [0.0, 0.70, 0.20]
    contents: compost
