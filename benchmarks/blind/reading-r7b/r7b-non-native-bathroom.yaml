name: r7b-non-native-bathroom
batch: "reading-r7b"
style: "non-native"
description: >
  This is bathroom shelf, not table, but is same thing. Standing at the back
  are three bottle: shampoo, conditioner and one of shower gel, the shampoo
  is most big. Before them is a glass with two toothbrush inside, one pink
  and one blue. Also razor of my husband and his shaving foam in can. Small
  towel is folded on left corner.
requests:
  - text: the biggest bottle
    targets: [bottle-1]
  - text: the blue toothbrush
    targets: [toothbrush-2]
  - text: a toothbrush
    targets: [toothbrush-1, toothbrush-2]
  - text: the hair dryer please
    targets: []
  - text: his shaving foam
    targets: [can-1]
  - text: the towel
    targets: [towel-1]
objects:
  - id: bottle-1
    category: bottle
    position: [-0.10, 0.25, 0.12]
    contents: shampoo
    size: 2
  - id: bottle-2
    category: bottle
    position: [0.0, 0.25, 0.09]
    contents: conditioner
    size: 1
  - id: bottle-3
    category: bottle
    position: [0.10, 0.25, 0.09]
    contents: shower gel
    size: 1
  - id: glass-1
    category: glass
    position: [0.0, 0.10, 0.05]
  - id: toothbrush-1
    category: toothbrush
    position: [-0.01, 0.10, 0.10]
    in: glass-1
    color: pink
  - id: toothbrush-2
    category: toothbrush
    position: [0.01, 0.10, 0.10]
    in: glass-1
    color: blue
  - id: razor-1
    category: razor
    position: [0.20, 0.10, 0.01]
  - id: can-1
    category: can
    position: [0.25, 0.20, 0.08]
    contents: shaving foam
  - id: towel-1
    category: towel
    position: [-0.35, 0.10, 0.02]
    state: folded
