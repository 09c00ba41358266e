name: r6a-terse-list-kitchen
batch: "reading-r6a"
style: "terse-list"
description: >
  Cutting board, half an onion on it. Big knife. Glass bowl, three lemons. Salt, pepper mill,
  two wooden spoons, tea towel.
requests:
  - text: "a lemon"
    targets: [lemon-1, lemon-2, lemon-3]
  - text: "the onion"
    targets: [onion-1]
  - text: "one of the wooden spoons"
    targets: [spoon-1, spoon-2]
  - text: "something to season this with"
    targets: [salt-1, mill-1]
  - text: "the big knife"
    targets: [knife-1]
  - text: "the cutting board"
    targets: [board-1]
objects:
  - id: board-1
    category: cutting board
    position: [0.0, 0.3, 0.01]
  - id: onion-1
    category: onion
    position: [0.05, 0.3, 0.045]
    rests_on: board-1
    state: half
  - id: knife-1
    category: knife
    position: [0.25, 0.25, 0.01]
    size: big
  - id: bowl-1
    category: bowl
    position: [-0.3, 0.5, 0.05]
    material: glass
  - id: lemon-1
    category: lemon
    position: [-0.32, 0.5, 0.04]
    in: bowl-1
  - id: lemon-2
    category: lemon
    position: [-0.28, 0.52, 0.04]
    in: bowl-1
  - id: lemon-3
    category: lemon
    position: [-0.3, 0.47, 0.08]
    in: bowl-1
  - id: salt-1
    category: salt shaker
    position: [0.3, 0.6, 0.05]
  - id: mill-1
    category: pepper mill
    position: [0.36, 0.6, 0.08]
  - id: spoon-1
    category: spoon
    position: [-0.1, 0.6, 0.01]
    material: wooden
  - id: spoon-2
    category: spoon
    position: [-0.05, 0.62, 0.01]
    material: wooden
  - id: towel-1
    category: tea towel
    position: [0.45, 0.2, 0.01]
