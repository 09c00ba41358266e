name: r13a-rows-grids-shed
batch: "reading-r13a"
style: "rows-grids"
description: >
  Potting table in the shed. Six terracotta pots in two rows of three. Front row:
  basil, basil, mint. Back row: empty, rosemary, empty - and the middle one at
  the back is cracked. Along the front edge, left to right, I've laid out a
  trowel, a hand fork, a dibber and the secateurs.
requests:
  - text: "a pot of basil"
    targets: [pot-f1, pot-f2]
  - text: "an empty pot"
    targets: [pot-b1, pot-b3]
  - text: "the mint"
    targets: [pot-f3]
  - text: "the second tool from the left"
    targets: [fork-1]
  - text: "the cracked pot"
    targets: [pot-b2]
  - text: "the pot of parsley"
    targets: []
objects:
  - id: pot-f1
    category: pot
    position: [-0.25, 0.35, 0.07]
    material: terracotta
    contents: basil
  - id: pot-f2
    category: pot
    position: [0.00, 0.35, 0.07]
    material: terracotta
    contents: basil
  - id: pot-f3
    category: pot
    position: [0.25, 0.35, 0.07]
    material: terracotta
    contents: mint
  - id: pot-b1
    category: pot
    position: [-0.25, 0.58, 0.07]
    material: terracotta
    state: empty
  - id: pot-b2
    category: pot
    position: [0.00, 0.58, 0.07]
    material: terracotta
    contents: rosemary
    state: cracked
  - id: pot-b3
    category: pot
    position: [0.25, 0.58, 0.07]
    material: terracotta
    state: empty
  - id: trowel-1
    category: trowel
    position: [-0.30, 0.10, 0.02]
  - id: fork-1
    category: hand fork
    position: [-0.10, 0.10, 0.02]
  - id: dibber-1
    category: dibber
    position: [0.10, 0.10, 0.02]
  - id: secateurs-1
    category: secateurs
    position: [0.30, 0.10, 0.02]
