name: r7b-terse-list-bathroom
batch: "reading-r7b"
style: "terse-list"
description: >
  Green toothbrush. Tube of toothpaste, cap off. Hairbrush, comb, razor. Bar
  of soap on a dish. Two folded towels.
requests:
  - text: the toothpaste
    targets: [tube-1]
  - text: a towel
    targets: [towel-1, towel-2]
  - text: something to do my hair with
    targets: [hairbrush-1, comb-1]
  - text: the soap
    targets: [soap-1]
  - text: pass me the razor
    targets: [razor-1]
objects:
  - id: toothbrush-1
    category: toothbrush
    position: [-0.30, 0.20, 0.01]
    color: green
  - id: tube-1
    category: tube
    position: [-0.20, 0.22, 0.015]
    contents: toothpaste
    state: open
  - id: hairbrush-1
    category: hairbrush
    position: [0.05, 0.30, 0.02]
  - id: comb-1
    category: comb
    position: [0.15, 0.25, 0.005]
  - id: razor-1
    category: razor
    position: [0.30, 0.20, 0.01]
  - id: dish-1
    category: soap dish
    position: [-0.10, 0.50, 0.01]
  - id: soap-1
    category: soap
    position: [-0.10, 0.50, 0.035]
    rests_on: dish-1
    kind: bar
  - id: towel-1
    category: towel
    position: [0.30, 0.55, 0.02]
    state: folded
  - id: towel-2
    category: towel
    position: [0.50, 0.55, 0.02]
    state: folded
