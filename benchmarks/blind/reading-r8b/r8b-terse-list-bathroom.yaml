name: r8b-terse-list-bathroom
batch: "reading-r8b"
style: "terse-list"
description: >
  Bathroom table - soap dish w/ soap, white towel (folded), razor,
  toothbrushes: green, pink. comb. shampoo bottle. small mirror
requests:
  - text: the pink toothbrush
    targets: [toothbrush-2]
  - text: can I have a toothbrush
    targets: [toothbrush-1, toothbrush-2]
  - text: the soap
    targets: [soap-1]
  - text: pass me the towel
    targets: [towel-1]
  - text: hand me the shampoo
    targets: [bottle-1]
  - text: the little mirror
    targets: [mirror-1]
objects:
  - id: soap-dish-1
    category: soap dish
    position: [-0.35, 0.3, 0.01]
  - id: soap-1
    category: soap
    rests_on: soap-dish-1
    position: [-0.35, 0.3, 0.03]
  - id: towel-1
    category: towel
    color: white
    state: folded
    position: [0.3, 0.25, 0.03]
  - id: razor-1
    category: razor
    position: [-0.1, 0.15, 0.01]
  - id: toothbrush-1
    category: toothbrush
    color: green
    position: [0.02, 0.2, 0.01]
  - id: toothbrush-2
    category: toothbrush
    color: pink
    position: [0.07, 0.2, 0.01]
  - id: comb-1
    category: comb
    position: [0.15, 0.1, 0.005]
  - id: bottle-1
    category: bottle
    contents: shampoo
    position: [-0.2, 0.55, 0.1]
  - id: mirror-1
    category: mirror
    size: small
    position: [0.2, 0.6, 0.1]
