name: r4a-terse-list-kitchen
batch: "reading-r4a"
style: "terse-list"
description: >
  Cutting board, big knife, small knife. Bowl with three lemons. Garlic,
  olive oil bottle, salt shaker, pepper grinder, tea towel.
requests:
  - text: "a lemon"
    targets: [lemon-1, lemon-2, lemon-3]
  - text: "give me the big knife"
    targets: [knife-1]
  - text: "pass the olive oil"
    targets: [bottle-1]
  - text: "a knife"
    targets: [knife-1, knife-2]
  - text: "the bowl of lemons"
    targets: [bowl-1]
  - text: "the salt"
    targets: [salt-1]
objects:
  - id: board-1
    category: cutting board
    position: [0.0, 0.3, 0.01]
  - id: knife-1
    category: knife
    position: [0.25, 0.25, 0.01]
    size: 2
  - id: knife-2
    category: knife
    position: [0.3, 0.35, 0.01]
    size: 1
  - id: bowl-1
    category: bowl
    position: [-0.3, 0.5, 0.04]
  - id: lemon-1
    category: lemon
    position: [-0.33, 0.49, 0.05]
    in: bowl-1
  - id: lemon-2
    category: lemon
    position: [-0.27, 0.49, 0.05]
    in: bowl-1
  - id: lemon-3
    category: lemon
    position: [-0.3, 0.53, 0.05]
    in: bowl-1
  - id: garlic-1
    category: garlic
    position: [-0.05, 0.55, 0.02]
  - id: bottle-1
    category: bottle
    position: [0.35, 0.6, 0.12]
    contents: olive oil
  - id: salt-1
    category: salt shaker
    position: [0.15, 0.65, 0.05]
  - id: pepper-1
    category: pepper grinder
    position: [0.22, 0.68, 0.08]
  - id: towel-1
    category: tea towel
    position: [-0.45, 0.2, 0.01]
