name: r12a-terse-list-bathroom
batch: "reading-r12a"
style: "terse-list"
description: >
  toothbrush, blue. toothbrush, green. toothpaste. soap dish with soap in it.
  razor. two folded towels, one white one grey. comb
requests:
  - text: my toothbrush, the green one
    targets: [toothbrush-2]
  - text: give me a toothbrush
    targets: [toothbrush-1, toothbrush-2]
  - text: pass me a towel
    targets: [towel-1, towel-2]
  - text: the grey towel
    targets: [towel-2]
  - text: soap please
    targets: [soap-1]
  - text: the razor
    targets: [razor-1]
objects:
  - id: toothbrush-1
    category: toothbrush
    position: [-0.25, 0.35, 0.01]
    color: blue
  - id: toothbrush-2
    category: toothbrush
    position: [-0.2, 0.36, 0.01]
    color: green
  - id: toothpaste-1
    category: toothpaste
    position: [-0.1, 0.38, 0.015]
  - id: soapdish-1
    category: soap dish
    position: [0.1, 0.45, 0.01]
  - id: soap-1
    category: soap
    position: [0.1, 0.45, 0.025]
    in: soapdish-1
  - id: razor-1
    category: razor
    position: [0.25, 0.2, 0.01]
  - id: towel-1
    category: towel
    position: [0.4, 0.3, 0.02]
    color: white
    state: folded
  - id: towel-2
    category: towel
    position: [0.4, 0.55, 0.02]
    color: grey
    state: folded
  - id: comb-1
    category: comb
    position: [-0.4, 0.15, 0.005]
