name: r13b-terse-list-kitchen
batch: "reading-r13b"
style: "terse-list"
description: >
  Blue mug, two spoons, bowl with three lemons, kettle, a tea towel, salt shaker.
requests:
  - text: pass me the mug
    targets: [mug-1]
  - text: a spoon please
    targets: [spoon-1, spoon-2]
  - text: can you grab me a lemon
    targets: [lemon-1, lemon-2, lemon-3]
  - text: the salt
    targets: [shaker-1]
  - text: hand me the pepper grinder
    targets: []
objects:
  - id: mug-1
    category: mug
    position: [-0.35, 0.25, 0.05]
    color: blue
  - id: spoon-1
    category: spoon
    position: [-0.15, 0.15, 0.01]
  - id: spoon-2
    category: spoon
    position: [-0.10, 0.15, 0.01]
  - id: bowl-1
    category: bowl
    position: [0.10, 0.40, 0.04]
  - id: lemon-1
    category: lemon
    position: [0.07, 0.39, 0.05]
    in: bowl-1
  - id: lemon-2
    category: lemon
    position: [0.13, 0.39, 0.05]
    in: bowl-1
  - id: lemon-3
    category: lemon
    position: [0.10, 0.43, 0.05]
    in: bowl-1
  - id: kettle-1
    category: kettle
    position: [0.40, 0.55, 0.12]
  - id: towel-1
    category: tea towel
    position: [0.35, 0.15, 0.01]
  - id: shaker-1
    category: salt shaker
    position: [-0.30, 0.50, 0.05]
