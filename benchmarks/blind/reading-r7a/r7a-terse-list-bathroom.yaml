name: r7a-terse-list-bathroom
batch: "reading-r7a"
style: "terse-list"
description: >
  sink shelf: green toothbrush, toothpaste, razor, soap dish w/ bar of soap, comb, 2 folded towels (white, grey), hand cream
requests:
  - text: the grey towel
    targets: [towel-2]
  - text: get me a towel
    targets: [towel-1, towel-2]
  - text: pass the soap
    targets: [soap-1]
  - text: toothbrush
    targets: [toothbrush-1]
  - text: where's the comb, can you hand it over
    targets: [comb-1]
objects:
  - id: toothbrush-1
    category: toothbrush
    color: green
    position: [-0.30, 0.10, 0.01]
  - id: toothpaste-1
    category: toothpaste
    position: [-0.22, 0.12, 0.02]
  - id: razor-1
    category: razor
    position: [-0.10, 0.10, 0.01]
  - id: dish-1
    category: soap dish
    position: [0.05, 0.12, 0.01]
  - id: soap-1
    category: soap
    kind: bar
    position: [0.05, 0.12, 0.03]
    rests_on: dish-1
  - id: comb-1
    category: comb
    position: [0.18, 0.10, 0.005]
  - id: towel-1
    category: towel
    color: white
    state: folded
    position: [0.35, 0.12, 0.03]
  - id: towel-2
    category: towel
    color: grey
    state: folded
    position: [0.50, 0.12, 0.03]
  - id: cream-1
    category: hand cream
    position: [0.25, 0.15, 0.03]
