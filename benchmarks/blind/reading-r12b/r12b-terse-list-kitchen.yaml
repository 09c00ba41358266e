name: r12b-terse-list-kitchen
batch: "reading-r12b"
style: "terse-list"
description: >
  Cutting board with half a loaf of bread on it, bread knife, bowl with three
  lemons, two wooden spoons, salt shaker, pepper grinder, tea towel.
requests:
  - text: a lemon
    targets: [lemon-1, lemon-2, lemon-3]
  - text: pass the bread knife
    targets: [knife-1]
  - text: I need the cutting board
    targets: [board-1]
  - text: one of the wooden spoons
    targets: [spoon-1, spoon-2]
  - text: the pepper
    targets: [grinder-1]
  - text: bring the bowl of lemons over
    targets: [bowl-1]
objects:
  - id: board-1
    category: cutting board
    position: [0.0, 0.3, 0.01]
  - id: bread-1
    category: bread
    position: [0.02, 0.31, 0.06]
    rests_on: board-1
    state: half
  - id: knife-1
    category: knife
    position: [0.2, 0.25, 0.01]
    kind: bread
  - id: bowl-1
    category: bowl
    position: [-0.35, 0.45, 0.04]
  - id: lemon-1
    category: lemon
    position: [-0.37, 0.44, 0.05]
    in: bowl-1
  - id: lemon-2
    category: lemon
    position: [-0.33, 0.46, 0.05]
    in: bowl-1
  - id: lemon-3
    category: lemon
    position: [-0.35, 0.48, 0.09]
    in: bowl-1
  - id: spoon-1
    category: spoon
    position: [0.35, 0.35, 0.01]
    material: wooden
  - id: spoon-2
    category: spoon
    position: [0.38, 0.38, 0.01]
    material: wooden
  - id: shaker-1
    category: salt shaker
    position: [0.1, 0.62, 0.04]
  - id: grinder-1
    category: pepper grinder
    position: [0.18, 0.63, 0.08]
  - id: towel-1
    category: tea towel
    position: [-0.4, 0.15, 0.01]
