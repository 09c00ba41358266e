name: r11a-rows-grids-shed
batch: "reading-r11a"
style: "rows-grids"
description: >
  There's a seed tray on the potting bench in the shed with nine little pots in it, three
  rows of three. The back row is tomatoes, the middle row is peppers and the front row is
  basil, except the middle pot of the front row never came up and is just soil. Along the
  right-hand edge of the bench there's a line of three terracotta pots, biggest at the
  back and smallest at the front.
requests:
  - text: "a basil pot"
    targets: [pot-f1, pot-f3]
  - text: "the pot where nothing came up"
    targets: [pot-f2]
  - text: "the middle tomato"
    targets: [pot-b2]
  - text: "one of the peppers"
    targets: [pot-m1, pot-m2, pot-m3]
  - text: "the biggest terracotta pot"
    targets: [terracotta-1]
  - text: "the smallest terracotta one"
    targets: [terracotta-3]
  - text: "the seed tray"
    targets: [tray-1]
objects:
  - id: tray-1
    category: seed tray
    position: [-0.1, 0.45, 0.02]
  - id: pot-b1
    category: pot
    position: [-0.18, 0.53, 0.04]
    in: tray-1
    plant: tomato
  - id: pot-b2
    category: pot
    position: [-0.1, 0.53, 0.04]
    in: tray-1
    plant: tomato
  - id: pot-b3
    category: pot
    position: [-0.02, 0.53, 0.04]
    in: tray-1
    plant: tomato
  - id: pot-m1
    category: pot
    position: [-0.18, 0.45, 0.04]
    in: tray-1
    plant: pepper
  - id: pot-m2
    category: pot
    position: [-0.1, 0.45, 0.04]
    in: tray-1
    plant: pepper
  - id: pot-m3
    category: pot
    position: [-0.02, 0.45, 0.04]
    in: tray-1
    plant: pepper
  - id: pot-f1
    category: pot
    position: [-0.18, 0.37, 0.04]
    in: tray-1
    plant: basil
  - id: pot-f2
    category: pot
    position: [-0.1, 0.37, 0.04]
    in: tray-1
    contents: soil
    state: empty
  - id: pot-f3
    category: pot
    position: [-0.02, 0.37, 0.04]
    in: tray-1
    plant: basil
  - id: terracotta-1
    category: pot
    position: [0.5, 0.7, 0.08]
    material: terracotta
    size: 3
  - id: terracotta-2
    category: pot
    position: [0.5, 0.45, 0.06]
    material: terracotta
    size: 2
  - id: terracotta-3
    category: pot
    position: [0.5, 0.2, 0.04]
    material: terracotta
    size: 1
