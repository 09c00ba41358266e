name: r9a-terse-list-kitchen
batch: "reading-r9a"
style: "terse-list"
description: >
  mug, two spoons, bowl with three lemons, a cutting board, knife on the board, tea towel.
requests:
  - text: pass me a spoon
    targets: [spoon-1, spoon-2]
  - text: a lemon please
    targets: [lemon-1, lemon-2, lemon-3]
  - text: the knife
    targets: [knife-1]
  - text: grab the mug
    targets: [mug-1]
  - text: the cutting board
    targets: [board-1]
objects:
  - id: mug-1
    category: mug
    position: [-0.35, 0.30, 0.05]
  - id: spoon-1
    category: spoon
    position: [-0.20, 0.15, 0.01]
  - id: spoon-2
    category: spoon
    position: [-0.15, 0.15, 0.01]
  - id: bowl-1
    category: bowl
    position: [0.05, 0.40, 0.04]
  - id: lemon-1
    category: lemon
    position: [0.03, 0.40, 0.05]
    in: bowl-1
  - id: lemon-2
    category: lemon
    position: [0.07, 0.41, 0.05]
    in: bowl-1
  - id: lemon-3
    category: lemon
    position: [0.05, 0.38, 0.07]
    in: bowl-1
  - id: board-1
    category: cutting board
    position: [0.30, 0.25, 0.01]
  - id: knife-1
    category: knife
    position: [0.30, 0.25, 0.03]
    rests_on: board-1
  - id: towel-1
    category: tea towel
    position: [0.50, 0.10, 0.01]
