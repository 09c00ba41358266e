name: r11b-rows-grids-seedlings
batch: "reading-r11b"
style: "rows-grids"
description: >
  On the potting bench, nine little pots in a three by three grid. Front row: tomatoes.
  Middle row: basil, except the middle pot, which is parsley. Back row: peppers, though the
  one on the right hasn't come up yet, just soil. To the right of the grid, a line of hand
  tools from left to right: trowel, hand fork, dibber, secateurs.
requests:
  - text: a tomato seedling
    targets: [pot-1, pot-2, pot-3]
  - text: the parsley
    targets: [pot-5]
  - text: the pepper pot that hasn't come up
    targets: [pot-9]
  - text: some basil
    targets: [pot-4, pot-6]
  - text: the third tool from the left
    targets: [dibber-1]
  - text: the secateurs
    targets: [secateurs-1]
  - text: the pot of mint
    targets: []
objects:
  - {id: pot-1, category: pot, position: [-0.2, 0.15, 0.04], contents: tomatoes, size: little}
  - {id: pot-2, category: pot, position: [-0.1, 0.15, 0.04], contents: tomatoes, size: little}
  - {id: pot-3, category: pot, position: [0.0, 0.15, 0.04], contents: tomatoes, size: little}
  - {id: pot-4, category: pot, position: [-0.2, 0.25, 0.04], contents: basil, size: little}
  - {id: pot-5, category: pot, position: [-0.1, 0.25, 0.04], contents: parsley, size: little}
  - {id: pot-6, category: pot, position: [0.0, 0.25, 0.04], contents: basil, size: little}
  - {id: pot-7, category: pot, position: [-0.2, 0.35, 0.04], contents: peppers, size: little}
  - {id: pot-8, category: pot, position: [-0.1, 0.35, 0.04], contents: peppers, size: little}
  - {id: pot-9, category: pot, position: [0.0, 0.35, 0.04], contents: peppers, size: little, state: not come up}
  - {id: trowel-1, category: trowel, position: [0.2, 0.25, 0.02]}
  - {id: fork-1, category: hand fork, position: [0.3, 0.25, 0.02]}
  - {id: dibber-1, category: dibber, position: [0.4, 0.25, 0.02]}
  - {id: secateurs-1, category: secateurs, position: [0.5, 0.25, 0.02]}
