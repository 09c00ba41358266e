name: r7b-terse-list-kitchen-counter
batch: "reading-r7b"
style: "terse-list"
description: >
  cutting board, bread knife, half a loaf, butter dish, bowl with three
  lemons, two glasses, jug
requests:
  - text: a lemon
    targets: [lemon-1, lemon-2, lemon-3]
  - text: pass the bowl with the lemons
    targets: [bowl-1]
  - text: can I have a glass
    targets: [glass-1, glass-2]
  - text: the bread knife
    targets: [knife-1]
  - text: the butter
    targets: [butter-dish-1]
objects:
  - id: board-1
    category: cutting board
    position: [-0.20, 0.30, 0.01]
  - id: knife-1
    category: knife
    position: [-0.45, 0.25, 0.01]
    kind: bread
  - id: bread-1
    category: loaf
    position: [0.05, 0.35, 0.05]
    state: half
  - id: butter-dish-1
    category: butter dish
    position: [0.25, 0.30, 0.03]
  - id: bowl-1
    category: bowl
    position: [0.10, 0.60, 0.04]
  - id: lemon-1
    category: lemon
    position: [0.07, 0.59, 0.05]
    in: bowl-1
  - id: lemon-2
    category: lemon
    position: [0.13, 0.58, 0.05]
    in: bowl-1
  - id: lemon-3
    category: lemon
    position: [0.10, 0.63, 0.05]
    in: bowl-1
  - id: glass-1
    category: glass
    position: [0.40, 0.50, 0.06]
  - id: glass-2
    category: glass
    position: [0.48, 0.52, 0.06]
  - id: jug-1
    category: jug
    position: [-0.40, 0.62, 0.10]
