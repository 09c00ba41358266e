name: "r3b-stacks-piles-laundry"
style: "stacks-piles"
batch: "reading-r3b"
description: >
  Folding table in the laundry room: on the left a pile of five folded towels,
  from the top: white, white, grey, navy, white. To the right of it a stack of
  three beige washcloths. Behind them a bottle of fabric softener and an empty
  laundry basket.
requests:
  - text: "the navy towel"
    targets: ["towel-2"]
  - text: "a white towel"
    targets: ["towel-1", "towel-4", "towel-5"]
  - text: "the grey one in the towel pile"
    targets: ["towel-3"]
  - text: "the bottom washcloth"
    targets: ["cloth-1"]
  - text: "the fabric softener"
    targets: ["bottle-1"]
objects:
  - id: "towel-1"
    category: "towel"
    position: [-0.3, 0.3, 0.02]
    color: "white"
    state: "folded"
  - id: "towel-2"
    category: "towel"
    position: [-0.3, 0.3, 0.06]
    rests_on: "towel-1"
    color: "navy"
    state: "folded"
  - id: "towel-3"
    category: "towel"
    position: [-0.3, 0.3, 0.1]
    rests_on: "towel-2"
    color: "grey"
    state: "folded"
  - id: "towel-4"
    category: "towel"
    position: [-0.3, 0.3, 0.14]
    rests_on: "towel-3"
    color: "white"
    state: "folded"
  - id: "towel-5"
    category: "towel"
    position: [-0.3, 0.3, 0.18]
    rests_on: "towel-4"
    color: "white"
    state: "folded"
  - id: "cloth-1"
    category: "washcloth"
    position: [0.05, 0.3, 0.01]
    color: "beige"
  - id: "cloth-2"
    category: "washcloth"
    position: [0.05, 0.3, 0.03]
    rests_on: "cloth-1"
    color: "beige"
  - id: "cloth-3"
    category: "washcloth"
    position: [0.05, 0.3, 0.05]
    rests_on: "cloth-2"
    color: "beige"
  - id: "bottle-1"
    category: "bottle"
    position: [-0.15, 0.65, 0.12]
    contents: "fabric softener"
  - id: "basket-1"
    category: "basket"
    position: [0.25, 0.65, 0.15]
    kind: "laundry"
    state: "empty"
