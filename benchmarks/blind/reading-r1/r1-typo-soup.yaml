name: r1-typo-soup
batch: reading-r1
style: typos
description: "Theres a bowl of soup in the midle, teh spon is next to it on the rigth, and two glases of water behind teh bowl. a bottel of olive oil on the left."
requests:
  - text: "the spoon"
    targets: ["spoon-1"]
  - text: "a glass of water"
    targets: ["glass-1", "glass-2"]
  - text: "the olive oil"
    targets: ["bottle-1"]
  - text: "the bowl of soup"
    targets: ["bowl-1"]
objects:
  - {id: "bowl-1", category: "bowl", position: [0.0, 0.35, 0.04], contents: "soup"}
  - {id: "spoon-1", category: "spoon", position: [0.14, 0.35, 0.01]}
  - {id: "glass-1", category: "glass", position: [-0.06, 0.55, 0.06], contents: "water"}
  - {id: "glass-2", category: "glass", position: [0.06, 0.55, 0.06], contents: "water"}
  - {id: "bottle-1", category: "bottle", position: [-0.25, 0.4, 0.12], contents: "olive oil"}
