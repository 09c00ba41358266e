name: r9a-operator-notes-bathroom
batch: "reading-r9a"
style: "operator-notes"
description: >
  Bathroom vanity top. Left to right along the back: soap dispenser (white), toothbrush cup
  containing 2 toothbrushes (one green, one purple), razor. Front row, left to right: hairbrush,
  folded hand towel, bar of soap on a dish. Nothing on the towel.
requests:
  - text: the green toothbrush
    targets: [brush-1]
  - text: a toothbrush
    targets: [brush-1, brush-2]
  - text: the soap
    targets: [soap-1, dispenser-1]
  - text: the bar of soap
    targets: [soap-1]
  - text: the comb
    targets: []
  - text: the towel
    targets: [towel-1]
objects:
  - id: dispenser-1
    category: soap dispenser
    position: [-0.30, 0.35, 0.08]
    color: white
  - id: cup-1
    category: cup
    position: [0.0, 0.35, 0.05]
  - id: brush-1
    category: toothbrush
    position: [-0.01, 0.35, 0.10]
    in: cup-1
    color: green
  - id: brush-2
    category: toothbrush
    position: [0.01, 0.35, 0.10]
    in: cup-1
    color: purple
  - id: razor-1
    category: razor
    position: [0.30, 0.35, 0.01]
  - id: hairbrush-1
    category: hairbrush
    position: [-0.30, 0.10, 0.02]
  - id: towel-1
    category: hand towel
    position: [0.0, 0.10, 0.02]
    state: folded
  - id: dish-1
    category: soap dish
    position: [0.30, 0.10, 0.01]
  - id: soap-1
    category: bar of soap
    position: [0.30, 0.10, 0.03]
    rests_on: dish-1
