name: r12a-terse-list-kitchen
batch: "reading-r12a"
style: "terse-list"
description: >
  Bowl with three lemons, two spoons, a mug, chopping board with the knife on
  it, salt and pepper shakers, one onion.
requests:
  - text: a lemon
    targets: [lemon-1, lemon-2, lemon-3]
  - text: pass me the knife
    targets: [knife-1]
  - text: I need the chopping board
    targets: [board-1]
  - text: grab me a spoon
    targets: [spoon-1, spoon-2]
  - text: the pepper
    targets: [shaker-2]
  - text: hand me a fork
    targets: []
objects:
  - id: bowl-1
    category: bowl
    position: [-0.35, 0.5, 0.04]
  - id: lemon-1
    category: lemon
    position: [-0.37, 0.49, 0.05]
    in: bowl-1
  - id: lemon-2
    category: lemon
    position: [-0.33, 0.52, 0.05]
    in: bowl-1
  - id: lemon-3
    category: lemon
    position: [-0.35, 0.47, 0.07]
    in: bowl-1
  - id: spoon-1
    category: spoon
    position: [0.3, 0.1, 0.005]
  - id: spoon-2
    category: spoon
    position: [0.34, 0.1, 0.005]
  - id: mug-1
    category: mug
    position: [0.42, 0.45, 0.05]
  - id: board-1
    category: chopping board
    position: [0.0, 0.25, 0.01]
  - id: knife-1
    category: knife
    position: [0.02, 0.25, 0.025]
    rests_on: board-1
  - id: shaker-1
    category: shaker
    position: [0.2, 0.62, 0.05]
    contents: salt
  - id: shaker-2
    category: shaker
    position: [0.25, 0.62, 0.05]
    contents: pepper
  - id: onion-1
    category: onion
    position: [-0.15, 0.3, 0.035]
