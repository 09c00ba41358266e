name: "r2-nonnative-bathroom-soaps"
batch: "reading-r2"
style: "non-native"
description: "In the bathroom on the shelf there is: one toothbrush electric, it stands most left; one bottle from mouthwash, green colour; a box with the cotton buds; the hairbrush; and the small basket where are inside two soaps, one is lavender, one is lemon. The basket is most right, and the things are in this order."
requests:
  - text: "the lavender soap"
    targets: ["soap-1"]
  - text: "the mouthwash"
    targets: ["bottle-1"]
  - text: "a soap"
    targets: ["soap-1", "soap-2"]
  - text: "the toothbrush"
    targets: ["tb-1"]
objects:
  - id: "tb-1"
    category: "toothbrush"
    position: [-0.26, 0.1, 0.1]
    kind: "electric"
  - id: "bottle-1"
    category: "bottle"
    position: [-0.13, 0.1, 0.1]
    contents: "mouthwash"
    color: "green"
  - id: "box-1"
    category: "box"
    position: [0.0, 0.1, 0.04]
    contents: "cotton bud"
  - id: "hairbrush-1"
    category: "hairbrush"
    position: [0.12, 0.1, 0.02]
  - id: "basket-1"
    category: "basket"
    position: [0.26, 0.1, 0.04]
  - id: "soap-1"
    category: "soap"
    position: [0.24, 0.1, 0.04]
    in: "basket-1"
    scent: "lavender"
  - id: "soap-2"
    category: "soap"
    position: [0.28, 0.1, 0.04]
    in: "basket-1"
    scent: "lemon"
