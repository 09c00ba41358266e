name: r13a-non-native-bathroom
batch: "reading-r13a"
style: "non-native"
description: >
  In bathroom on the little table near of sink is: toothbrush green and
  toothbrush pink, both they stand in one glass. Tube of toothpaste, is almost
  finish. Soap in the dish, the dish is white. One razor, and shaving foam in
  can. Also is a comb, black. Two towel small folded one on the other, the under
  is grey, the upper is white.
requests:
  - text: "the pink toothbrush"
    targets: [toothbrush-2]
  - text: "a toothbrush"
    targets: [toothbrush-1, toothbrush-2]
  - text: "the grey towel"
    targets: [towel-1]
  - text: "toothpaste"
    targets: [tube-1]
  - text: "the soap"
    targets: [soap-1]
  - text: "a hairbrush"
    targets: []
objects:
  - id: glass-1
    category: glass
    position: [-0.20, 0.35, 0.05]
  - id: toothbrush-1
    category: toothbrush
    position: [-0.21, 0.35, 0.10]
    in: glass-1
    color: green
  - id: toothbrush-2
    category: toothbrush
    position: [-0.19, 0.35, 0.10]
    in: glass-1
    color: pink
  - id: tube-1
    category: tube
    position: [-0.05, 0.20, 0.015]
    contents: toothpaste
    state: almost finished
  - id: dish-1
    category: soap dish
    position: [0.10, 0.35, 0.01]
    color: white
  - id: soap-1
    category: soap
    position: [0.10, 0.35, 0.025]
    in: dish-1
  - id: razor-1
    category: razor
    position: [0.25, 0.20, 0.01]
  - id: can-1
    category: can
    position: [0.30, 0.40, 0.08]
    contents: shaving foam
  - id: comb-1
    category: comb
    position: [0.00, 0.12, 0.005]
    color: black
  - id: towel-1
    category: towel
    position: [-0.35, 0.15, 0.02]
    color: grey
    size: small
    state: folded
  - id: towel-2
    category: towel
    position: [-0.35, 0.15, 0.05]
    rests_on: towel-1
    color: white
    size: small
    state: folded
