name: r6b-terse-list-kitchen
batch: "reading-r6b"
style: "terse-list"
description: >
  mug, two spoons, bowl with three lemons, cutting board, bread knife on the board, tea towel
requests:
  - text: a spoon
    targets: [spoon-1, spoon-2]
  - text: can you hand me one of the lemons
    targets: [lemon-1, lemon-2, lemon-3]
  - text: the knife
    targets: [knife-1]
  - text: pass me the mug
    targets: [mug-1]
  - text: the board
    targets: [board-1]
objects:
  - id: mug-1
    category: mug
    position: [0.32, 0.30, 0.05]
  - id: spoon-1
    category: spoon
    position: [0.42, 0.18, 0.005]
  - id: spoon-2
    category: spoon
    position: [0.47, 0.21, 0.005]
  - id: bowl-1
    category: bowl
    position: [-0.30, 0.40, 0.04]
  - id: lemon-1
    category: lemon
    position: [-0.33, 0.41, 0.05]
    in: bowl-1
  - id: lemon-2
    category: lemon
    position: [-0.27, 0.38, 0.05]
    in: bowl-1
  - id: lemon-3
    category: lemon
    position: [-0.30, 0.44, 0.06]
    in: bowl-1
  - id: board-1
    category: cutting board
    position: [0.00, 0.30, 0.01]
  - id: knife-1
    category: bread knife
    position: [0.00, 0.30, 0.03]
    rests_on: board-1
  - id: towel-1
    category: tea towel
    position: [-0.10, 0.10, 0.005]
