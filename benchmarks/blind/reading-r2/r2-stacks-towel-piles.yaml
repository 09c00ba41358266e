name: "r2-stacks-towel-piles"
batch: "reading-r2"
style: "stacks-piles"
description: "Two piles of folded towels on the bathroom shelf. The left pile is three bath towels: navy at the bottom, then white, then navy again. The right pile is four hand towels, which are smaller, alternating grey and yellow starting with grey at the bottom. There's a bar of soap sitting on top of the right-hand pile, and between the two piles is a candle standing in a glass holder."
requests:
  - text: "a navy towel"
    targets: ["bt-1", "bt-3"]
  - text: "the top hand towel"
    targets: ["ht-4"]
  - text: "the soap"
    targets: ["soap-1"]
  - text: "a grey towel"
    targets: ["ht-1", "ht-3"]
objects:
  - id: "bt-1"
    category: "towel"
    position: [-0.2, 0.12, 0.02]
    kind: "bath"
    size: 2
    state: "folded"
    color: "navy"
  - id: "bt-2"
    category: "towel"
    position: [-0.2, 0.12, 0.06]
    rests_on: "bt-1"
    kind: "bath"
    size: 2
    state: "folded"
    color: "white"
  - id: "bt-3"
    category: "towel"
    position: [-0.2, 0.12, 0.1]
    rests_on: "bt-2"
    kind: "bath"
    size: 2
    state: "folded"
    color: "navy"
  - id: "ht-1"
    category: "towel"
    position: [0.2, 0.12, 0.015]
    kind: "hand"
    size: 1
    state: "folded"
    color: "grey"
  - id: "ht-2"
    category: "towel"
    position: [0.2, 0.12, 0.045]
    rests_on: "ht-1"
    kind: "hand"
    size: 1
    state: "folded"
    color: "yellow"
  - id: "ht-3"
    category: "towel"
    position: [0.2, 0.12, 0.075]
    rests_on: "ht-2"
    kind: "hand"
    size: 1
    state: "folded"
    color: "grey"
  - id: "ht-4"
    category: "towel"
    position: [0.2, 0.12, 0.105]
    rests_on: "ht-3"
    kind: "hand"
    size: 1
    state: "folded"
    color: "yellow"
  - id: "soap-1"
    category: "soap"
    position: [0.2, 0.12, 0.135]
    rests_on: "ht-4"
  - id: "holder-1"
    category: "candle holder"
    position: [0.0, 0.12, 0.05]
    material: "glass"
  - id: "candle-1"
    category: "candle"
    position: [0.0, 0.12, 0.09]
    in: "holder-1"
