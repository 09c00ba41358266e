name: r6a-terse-list-bathroom
batch: "reading-r6a"
style: "terse-list"
description: >
  bathroom counter: cup w/ two toothbrushes, toothpaste, bar of soap, a razor, comb, small towel (folded)
requests:
  - text: "a toothbrush"
    targets: [toothbrush-1, toothbrush-2]
  - text: "the toothpaste"
    targets: [toothpaste-1]
  - text: "pass me the towel"
    targets: [towel-1]
  - text: "the comb please"
    targets: [comb-1]
  - text: "the hairdryer"
    targets: []
objects:
  - id: cup-1
    category: cup
    position: [-0.3, 0.4, 0.05]
  - id: toothbrush-1
    category: toothbrush
    position: [-0.31, 0.4, 0.1]
    in: cup-1
  - id: toothbrush-2
    category: toothbrush
    position: [-0.29, 0.4, 0.1]
    in: cup-1
  - id: toothpaste-1
    category: toothpaste
    position: [-0.15, 0.3, 0.015]
  - id: soap-1
    category: soap
    position: [0.05, 0.35, 0.015]
    kind: bar
  - id: razor-1
    category: razor
    position: [0.2, 0.3, 0.01]
  - id: comb-1
    category: comb
    position: [0.3, 0.2, 0.005]
  - id: towel-1
    category: towel
    position: [0.4, 0.45, 0.02]
    size: small
    state: folded
