name: r9b-rows-grids-shed
batch: "reading-r9b"
style: "rows-grids"
description: >
  Seedling trays are lined up along the shed bench: four small pots in a line, left to right
  basil, basil, mint, parsley. The last one is wilting. Behind them lies a row of hand tools,
  a fork, a trowel and a pair of secateurs, in that order from the left.
requests:
  - text: the wilting pot
    targets: [pot-4]
  - text: a basil pot
    targets: [pot-1, pot-2]
  - text: the second pot from the right
    targets: [pot-3]
  - text: the secateurs
    targets: [secateurs-1]
  - text: the tool in the middle
    targets: [trowel-1]
objects:
  - {id: pot-1, category: pot, plant: basil, position: [-0.3, 0.2, 0.04]}
  - {id: pot-2, category: pot, plant: basil, position: [-0.1, 0.2, 0.04]}
  - {id: pot-3, category: pot, plant: mint, position: [0.1, 0.2, 0.04]}
  - {id: pot-4, category: pot, plant: parsley, state: wilting, position: [0.3, 0.2, 0.04]}
  - {id: fork-1, category: hand fork, position: [-0.2, 0.45, 0.01]}
  - {id: trowel-1, category: trowel, position: [0.0, 0.45, 0.01]}
  - {id: secateurs-1, category: secateurs, position: [0.2, 0.45, 0.01]}
