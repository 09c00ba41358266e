name: r8b-terse-list-kitchen
batch: "reading-r8b"
style: "terse-list"
description: >
  cutting board, knife on it; bowl with three lemons; 2 limes; salt
  shaker + pepper grinder; tea towel
requests:
  - text: a lemon
    targets: [lemon-1, lemon-2, lemon-3]
  - text: give me something citrusy
    targets: [lemon-1, lemon-2, lemon-3, lime-1, lime-2]
  - text: the knife
    targets: [knife-1]
  - text: I need the board
    targets: [board-1]
  - text: pepper
    targets: [grinder-1]
objects:
  - id: board-1
    category: cutting board
    position: [0.0, 0.2, 0.01]
  - id: knife-1
    category: knife
    rests_on: board-1
    position: [0.02, 0.2, 0.025]
  - id: bowl-1
    category: bowl
    position: [-0.35, 0.45, 0.04]
  - id: lemon-1
    category: lemon
    in: bowl-1
    position: [-0.37, 0.44, 0.05]
  - id: lemon-2
    category: lemon
    in: bowl-1
    position: [-0.33, 0.46, 0.05]
  - id: lemon-3
    category: lemon
    in: bowl-1
    position: [-0.35, 0.48, 0.08]
  - id: lime-1
    category: lime
    position: [-0.15, 0.5, 0.025]
  - id: lime-2
    category: lime
    position: [-0.1, 0.52, 0.025]
  - id: shaker-1
    category: salt shaker
    position: [0.3, 0.55, 0.05]
  - id: grinder-1
    category: pepper grinder
    position: [0.36, 0.55, 0.08]
  - id: towel-1
    category: tea towel
    position: [0.4, 0.15, 0.01]
