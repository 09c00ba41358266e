name: "r2-typos-bathroom"
batch: "reading-r2"
style: "typos"
description: "Bathroom shelf: a bottel of conditoner, a tub of hair gell, a razer, a pack of cotten wool, and two toothbrushs standing in a cup at the end."
requests:
  - text: "the conditioner"
    targets: ["bottle-1"]
  - text: "a toothbrush"
    targets: ["tb-1", "tb-2"]
  - text: "the hair gel"
    targets: ["tub-1"]
  - text: "the cotton wool"
    targets: ["pack-1"]
objects:
  - id: "bottle-1"
    category: "bottle"
    position: [-0.28, 0.1, 0.1]
    contents: "conditioner"
  - id: "tub-1"
    category: "tub"
    position: [-0.15, 0.1, 0.03]
    contents: "hair gel"
  - id: "razor-1"
    category: "razor"
    position: [-0.03, 0.1, 0.01]
  - id: "pack-1"
    category: "pack"
    position: [0.1, 0.1, 0.04]
    contents: "cotton wool"
  - id: "cup-1"
    category: "cup"
    position: [0.26, 0.1, 0.05]
  - id: "tb-1"
    category: "toothbrush"
    position: [0.25, 0.1, 0.1]
    in: "cup-1"
  - id: "tb-2"
    category: "toothbrush"
    position: [0.27, 0.1, 0.1]
    in: "cup-1"
