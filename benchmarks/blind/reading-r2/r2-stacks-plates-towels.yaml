name: "r2-stacks-plates-towels"
batch: "reading-r2"
style: "stacks-piles"
description: "Two stacks of plates on the kitchen counter. The left stack has four plates, from the bottom up: white, white, blue, white. The right stack has three, all green. Behind the one on the right is a pile of three folded tea towels - striped on the bottom, plain in the middle, checked on top. A single mug stands just to the left of the left stack."
requests:
  - text: "the blue plate"
    targets: ["pl-l-3"]
  - text: "a green plate"
    targets: ["pl-r-1", "pl-r-2", "pl-r-3"]
  - text: "the checked tea towel"
    targets: ["tt-3"]
  - text: "the bottom plate of the left stack"
    targets: ["pl-l-1"]
objects:
  - id: "pl-l-1"
    category: "plate"
    position: [-0.15, 0.35, 0.01]
    color: "white"
  - id: "pl-l-2"
    category: "plate"
    position: [-0.15, 0.35, 0.03]
    rests_on: "pl-l-1"
    color: "white"
  - id: "pl-l-3"
    category: "plate"
    position: [-0.15, 0.35, 0.05]
    rests_on: "pl-l-2"
    color: "blue"
  - id: "pl-l-4"
    category: "plate"
    position: [-0.15, 0.35, 0.07]
    rests_on: "pl-l-3"
    color: "white"
  - id: "pl-r-1"
    category: "plate"
    position: [0.15, 0.35, 0.01]
    color: "green"
  - id: "pl-r-2"
    category: "plate"
    position: [0.15, 0.35, 0.03]
    rests_on: "pl-r-1"
    color: "green"
  - id: "pl-r-3"
    category: "plate"
    position: [0.15, 0.35, 0.05]
    rests_on: "pl-r-2"
    color: "green"
  - id: "tt-1"
    category: "tea towel"
    position: [0.15, 0.6, 0.01]
    state: "folded"
    pattern: "striped"
  - id: "tt-2"
    category: "tea towel"
    position: [0.15, 0.6, 0.03]
    rests_on: "tt-1"
    state: "folded"
    pattern: "plain"
  - id: "tt-3"
    category: "tea towel"
    position: [0.15, 0.6, 0.05]
    rests_on: "tt-2"
    state: "folded"
    pattern: "checked"
  - id: "mug-1"
    category: "mug"
    position: [-0.33, 0.35, 0.05]
