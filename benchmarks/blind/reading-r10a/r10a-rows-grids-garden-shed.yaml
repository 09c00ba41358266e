name: r10a-rows-grids-garden-shed
batch: "reading-r10a"
style: "rows-grids"
description: >
  Seedlings on the potting bench: twelve little pots in a grid, three rows of four. The front
  row is all tomatoes, the middle row peppers, the back row basil. The second pot from the
  left in the middle row is just soil, nothing came up. Watering can to the right of the
  grid, trowel in front of the can.
requests:
  - text: a pot of basil
    targets: [pot-9, pot-10, pot-11, pot-12]
  - text: the pot where nothing came up
    targets: [pot-6]
  - text: the front right pot
    targets: [pot-4]
  - text: one of the pepper pots
    targets: [pot-5, pot-7, pot-8]
  - text: the watering can
    targets: [can-1]
  - text: the pot at the back on the far left
    targets: [pot-9]
objects:
  - id: pot-1
    category: pot
    position: [-0.3, 0.2, 0.04]
    plant: tomato
  - id: pot-2
    category: pot
    position: [-0.15, 0.2, 0.04]
    plant: tomato
  - id: pot-3
    category: pot
    position: [0.0, 0.2, 0.04]
    plant: tomato
  - id: pot-4
    category: pot
    position: [0.15, 0.2, 0.04]
    plant: tomato
  - id: pot-5
    category: pot
    position: [-0.3, 0.35, 0.04]
    plant: pepper
  - id: pot-6
    category: pot
    position: [-0.15, 0.35, 0.04]
    contents: soil
  - id: pot-7
    category: pot
    position: [0.0, 0.35, 0.04]
    plant: pepper
  - id: pot-8
    category: pot
    position: [0.15, 0.35, 0.04]
    plant: pepper
  - id: pot-9
    category: pot
    position: [-0.3, 0.5, 0.04]
    plant: basil
  - id: pot-10
    category: pot
    position: [-0.15, 0.5, 0.04]
    plant: basil
  - id: pot-11
    category: pot
    position: [0.0, 0.5, 0.04]
    plant: basil
  - id: pot-12
    category: pot
    position: [0.15, 0.5, 0.04]
    plant: basil
  - id: can-1
    category: watering can
    position: [0.42, 0.35, 0.12]
  - id: trowel-1
    category: trowel
    position: [0.42, 0.15, 0.02]
