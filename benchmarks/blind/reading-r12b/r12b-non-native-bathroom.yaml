name: r12b-non-native-bathroom
batch: "reading-r12b"
style: "non-native"
description: >
  In bathroom, on the small table next of sink: toothbrush blue and toothbrush
  green, both are inside the cup. Soap, it is bar, white. One razor. Bottle of
  shampoo is big, conditioner bottle is more small. Towel is folded and on
  towel is lying hairbrush.
requests:
  - text: the green toothbrush
    targets: [toothbrush-2]
  - text: give me a toothbrush
    targets: [toothbrush-1, toothbrush-2]
  - text: the bigger bottle
    targets: [bottle-1]
  - text: pass me the towel
    targets: [towel-1]
  - text: the soap
    targets: [soap-1]
  - text: some toothpaste
    targets: []
objects:
  - id: cup-1
    category: cup
    position: [-0.2, 0.3, 0.05]
  - id: toothbrush-1
    category: toothbrush
    position: [-0.21, 0.3, 0.1]
    in: cup-1
    color: blue
  - id: toothbrush-2
    category: toothbrush
    position: [-0.19, 0.31, 0.1]
    in: cup-1
    color: green
  - id: soap-1
    category: soap
    position: [0.0, 0.2, 0.015]
    kind: bar
    color: white
  - id: razor-1
    category: razor
    position: [0.1, 0.15, 0.01]
  - id: bottle-1
    category: bottle
    position: [0.2, 0.4, 0.1]
    contents: shampoo
    size: 2
  - id: bottle-2
    category: bottle
    position: [0.3, 0.4, 0.08]
    contents: conditioner
    size: 1
  - id: towel-1
    category: towel
    position: [-0.05, 0.45, 0.02]
    state: folded
  - id: hairbrush-1
    category: hairbrush
    position: [-0.05, 0.45, 0.05]
    rests_on: towel-1
