name: "r3a-non-native-bathroom"
style: "non-native"
batch: "reading-r3a"
description: >
  It is a small table in our bathroom. On it I have put: toothbrush two, one is
  green and one is pink, a toothpaste tube, a soap which is lying in the soap
  dish, the shampoo bottle big and the shampoo bottle small, and a towel,
  folded. The towel is most left, the bottles are in back, the soap dish is
  in front of the bottles.
requests:
  - text: "the pink toothbrush"
    targets: ["tb-2"]
  - text: "bring the smaller shampoo"
    targets: ["bottle-2"]
  - text: "the soap"
    targets: ["soap-1"]
  - text: "I need the toothpaste"
    targets: ["tube-1"]
  - text: "the towel"
    targets: ["towel-1"]
objects:
  - id: "tb-1"
    category: "toothbrush"
    position: [-0.05, 0.25, 0.01]
    color: "green"
  - id: "tb-2"
    category: "toothbrush"
    position: [0.00, 0.25, 0.01]
    color: "pink"
  - id: "tube-1"
    category: "tube"
    position: [0.08, 0.22, 0.015]
    contents: "toothpaste"
  - id: "dish-1"
    category: "soap dish"
    position: [0.25, 0.35, 0.015]
  - id: "soap-1"
    category: "soap"
    position: [0.25, 0.35, 0.03]
    in: "dish-1"
  - id: "bottle-1"
    category: "bottle"
    position: [0.15, 0.60, 0.11]
    contents: "shampoo"
    size: 2
  - id: "bottle-2"
    category: "bottle"
    position: [0.30, 0.60, 0.07]
    contents: "shampoo"
    size: 1
  - id: "towel-1"
    category: "towel"
    position: [-0.35, 0.40, 0.03]
    state: "folded"
