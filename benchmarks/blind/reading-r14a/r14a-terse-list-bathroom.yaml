name: r14a-terse-list-bathroom
batch: "reading-r14a"
style: "terse-list"
description: >
  Toothbrush, tube of toothpaste, razor, 2 towels (one white, one green),
  soap dish w/ bar of soap, comb, nail clippers, box of cotton buds.
requests:
  - text: hand me a towel
    targets: [towel-1, towel-2]
  - text: the green towel
    targets: [towel-2]
  - text: can I have the soap
    targets: [soap-1]
  - text: the comb
    targets: [comb-1]
  - text: pass the hairdryer
    targets: []
  - text: cotton buds please
    targets: [box-1]
objects:
  - id: toothbrush-1
    category: toothbrush
    position: [-0.30, 0.25, 0.01]
  - id: tube-1
    category: tube
    position: [-0.22, 0.27, 0.015]
    contents: toothpaste
  - id: razor-1
    category: razor
    position: [0.05, 0.20, 0.01]
  - id: towel-1
    category: towel
    position: [0.40, 0.30, 0.03]
    color: white
  - id: towel-2
    category: towel
    position: [0.40, 0.55, 0.03]
    color: green
  - id: dish-1
    category: soap dish
    position: [-0.10, 0.45, 0.01]
  - id: soap-1
    category: soap
    position: [-0.10, 0.45, 0.025]
    in: dish-1
    kind: bar
  - id: comb-1
    category: comb
    position: [0.15, 0.30, 0.005]
  - id: clippers-1
    category: nail clippers
    position: [0.12, 0.12, 0.008]
  - id: box-1
    category: box
    position: [-0.40, 0.50, 0.04]
    contents: cotton buds
