name: r7a-containers-bathroom
batch: "reading-r7a"
style: "containers"
description: >
  Bathroom counter. The toothbrush cup has two toothbrushes in it, a pink one and a blue one.
  There's a little basket holding a bottle of shampoo and a bottle of conditioner, plus a jar of cotton buds with the lid off and a soap dispenser by the tap.
  Oh, and my zip bag of makeup is there too, with a lipstick and a mascara in it.
requests:
  - text: the pink toothbrush
    targets: [toothbrush-1]
  - text: a toothbrush
    targets: [toothbrush-1, toothbrush-2]
  - text: pass me the shampoo
    targets: [bottle-1]
  - text: hand me a bottle
    targets: [bottle-1, bottle-2]
  - text: the cotton buds
    targets: [jar-1]
  - text: my lipstick
    targets: [lipstick-1]
  - text: the hairbrush
    targets: []
objects:
  - id: cup-1
    category: cup
    kind: toothbrush
    position: [-0.35, 0.30, 0.05]
  - id: toothbrush-1
    category: toothbrush
    color: pink
    position: [-0.36, 0.30, 0.10]
    in: cup-1
  - id: toothbrush-2
    category: toothbrush
    color: blue
    position: [-0.34, 0.30, 0.10]
    in: cup-1
  - id: basket-1
    category: basket
    position: [-0.05, 0.45, 0.06]
  - id: bottle-1
    category: bottle
    contents: shampoo
    position: [-0.08, 0.45, 0.10]
    in: basket-1
  - id: bottle-2
    category: bottle
    contents: conditioner
    position: [-0.02, 0.45, 0.10]
    in: basket-1
  - id: jar-1
    category: jar
    contents: cotton buds
    state: open
    position: [0.15, 0.35, 0.05]
  - id: dispenser-1
    category: soap dispenser
    position: [0.00, 0.70, 0.08]
  - id: bag-1
    category: makeup bag
    kind: zip
    position: [0.40, 0.25, 0.04]
  - id: lipstick-1
    category: lipstick
    position: [0.39, 0.25, 0.03]
    in: bag-1
  - id: mascara-1
    category: mascara
    position: [0.42, 0.25, 0.03]
    in: bag-1
