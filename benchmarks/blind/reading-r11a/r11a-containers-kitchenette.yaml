name: r11a-containers-kitchenette
batch: "reading-r11a"
style: "containers"
description: >
  On the worktop in the office kitchenette: a teapot with its lid on and a used tea bag
  still inside. A sugar bowl, also with its lid on, and a teaspoon inside it. A little
  jug of milk. Two mugs, a tall one with a spoon in it and a short one that's empty. And
  the biscuit tin, open, with four biscuits left in it.
requests:
  - text: "the tea bag"
    targets: [teabag-1]
  - text: "a spoon"
    targets: [teaspoon-1, spoon-1]
  - text: "the empty mug"
    targets: [mug-2]
  - text: "the tall mug"
    targets: [mug-1]
  - text: "a biscuit"
    targets: [biscuit-1, biscuit-2, biscuit-3, biscuit-4]
  - text: "the milk"
    targets: [jug-1]
  - text: "the sugar"
    targets: [sugarbowl-1]
objects:
  - id: teapot-1
    category: teapot
    position: [-0.35, 0.5, 0.08]
  - id: lid-1
    category: lid
    position: [-0.35, 0.5, 0.16]
    rests_on: teapot-1
  - id: teabag-1
    category: tea bag
    position: [-0.35, 0.5, 0.03]
    in: teapot-1
    state: used
  - id: sugarbowl-1
    category: sugar bowl
    position: [-0.1, 0.45, 0.04]
  - id: lid-2
    category: lid
    position: [-0.1, 0.45, 0.085]
    rests_on: sugarbowl-1
  - id: teaspoon-1
    category: teaspoon
    position: [-0.1, 0.45, 0.04]
    in: sugarbowl-1
  - id: jug-1
    category: jug
    position: [0.1, 0.5, 0.05]
    size: little
    contents: milk
  - id: mug-1
    category: mug
    position: [0.25, 0.3, 0.06]
    size: 2
  - id: spoon-1
    category: spoon
    position: [0.25, 0.3, 0.1]
    in: mug-1
  - id: mug-2
    category: mug
    position: [0.4, 0.3, 0.04]
    size: 1
    state: empty
  - id: tin-1
    category: tin
    position: [0.0, 0.2, 0.04]
    kind: biscuit
    state: open
  - id: biscuit-1
    category: biscuit
    position: [-0.03, 0.19, 0.02]
    in: tin-1
  - id: biscuit-2
    category: biscuit
    position: [0.03, 0.19, 0.02]
    in: tin-1
  - id: biscuit-3
    category: biscuit
    position: [-0.03, 0.22, 0.02]
    in: tin-1
  - id: biscuit-4
    category: biscuit
    position: [0.03, 0.22, 0.02]
    in: tin-1
