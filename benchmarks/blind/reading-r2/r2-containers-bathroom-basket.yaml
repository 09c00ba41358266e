name: "r2-containers-bathroom-basket"
batch: "reading-r2"
style: "containers"
description: "On the bathroom shelf there's a wicker basket with three rolled-up flannels in it: white, white and blue. To its right is a soap dish with a bar of soap on it, and beyond that a glass with two toothbrushes standing in it. At the far right end is a bottle of bubble bath, nearly empty."
requests:
  - text: "the blue flannel"
    targets: ["flannel-3"]
  - text: "the soap"
    targets: ["soap-1"]
  - text: "a toothbrush"
    targets: ["tb-1", "tb-2"]
  - text: "the soap dish"
    targets: ["dish-1"]
objects:
  - id: "basket-1"
    category: "basket"
    position: [-0.26, 0.1, 0.05]
    material: "wicker"
  - id: "flannel-1"
    category: "flannel"
    position: [-0.3, 0.1, 0.05]
    in: "basket-1"
    color: "white"
    state: "rolled"
  - id: "flannel-2"
    category: "flannel"
    position: [-0.26, 0.1, 0.05]
    in: "basket-1"
    color: "white"
    state: "rolled"
  - id: "flannel-3"
    category: "flannel"
    position: [-0.22, 0.1, 0.05]
    in: "basket-1"
    color: "blue"
    state: "rolled"
  - id: "dish-1"
    category: "soap dish"
    position: [-0.06, 0.1, 0.01]
  - id: "soap-1"
    category: "soap"
    position: [-0.06, 0.1, 0.03]
    rests_on: "dish-1"
  - id: "glass-1"
    category: "glass"
    position: [0.1, 0.1, 0.06]
  - id: "tb-1"
    category: "toothbrush"
    position: [0.09, 0.1, 0.1]
    in: "glass-1"
  - id: "tb-2"
    category: "toothbrush"
    position: [0.11, 0.1, 0.1]
    in: "glass-1"
  - id: "bottle-1"
    category: "bottle"
    position: [0.27, 0.1, 0.1]
    contents: "bubble bath"
    state: "nearly empty"
