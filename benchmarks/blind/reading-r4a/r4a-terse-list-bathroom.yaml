name: r4a-terse-list-bathroom
batch: "reading-r4a"
style: "terse-list"
description: >
  Toothbrush cup, two toothbrushes in it, one green, one white. Toothpaste.
  Soap dish w/ a bar of soap. Razor, comb, nail clippers. Hand towel, folded.
requests:
  - text: "my toothbrush"
    targets: [toothbrush-1, toothbrush-2]
  - text: "the green toothbrush"
    targets: [toothbrush-1]
  - text: "the soap"
    targets: [soap-1]
  - text: "a towel"
    targets: [towel-1]
  - text: "pass me the hairbrush"
    targets: []
objects:
  - id: cup-1
    category: cup
    position: [-0.2, 0.5, 0.05]
  - id: toothbrush-1
    category: toothbrush
    position: [-0.21, 0.5, 0.09]
    in: cup-1
    color: green
  - id: toothbrush-2
    category: toothbrush
    position: [-0.19, 0.5, 0.09]
    in: cup-1
    color: white
  - id: toothpaste-1
    category: toothpaste
    position: [-0.05, 0.45, 0.015]
  - id: soapdish-1
    category: soap dish
    position: [0.2, 0.5, 0.01]
  - id: soap-1
    category: soap
    position: [0.2, 0.5, 0.025]
    in: soapdish-1
  - id: razor-1
    category: razor
    position: [0.35, 0.3, 0.01]
  - id: comb-1
    category: comb
    position: [0.1, 0.25, 0.005]
  - id: clippers-1
    category: nail clippers
    position: [-0.1, 0.2, 0.005]
  - id: towel-1
    category: hand towel
    position: [0.45, 0.55, 0.02]
    state: folded
