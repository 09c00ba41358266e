name: r4b-terse-list-kitchen
batch: "reading-r4b"
style: "terse-list"
description: >
  Cutting board, big knife, small knife, bowl with four tomatoes, an onion,
  salt shaker, pepper grinder, tea towel.
requests:
  - text: the big knife
    targets: [knife-1]
  - text: a knife
    targets: [knife-1, knife-2]
  - text: hand me a tomato
    targets: [tomato-1, tomato-2, tomato-3, tomato-4]
  - text: the bowl with the tomatoes
    targets: [bowl-1]
  - text: pepper
    targets: [grinder-1]
  - text: the onion
    targets: [onion-1]
objects:
  - {id: board-1, category: cutting board, position: [0.0, 0.35, 0.01]}
  - {id: knife-1, category: knife, size: 2, position: [0.22, 0.30, 0.01]}
  - {id: knife-2, category: knife, size: 1, position: [0.28, 0.25, 0.01]}
  - {id: bowl-1, category: bowl, position: [-0.30, 0.50, 0.05]}
  - {id: tomato-1, category: tomato, in: bowl-1, position: [-0.33, 0.50, 0.05]}
  - {id: tomato-2, category: tomato, in: bowl-1, position: [-0.27, 0.50, 0.05]}
  - {id: tomato-3, category: tomato, in: bowl-1, position: [-0.30, 0.53, 0.05]}
  - {id: tomato-4, category: tomato, in: bowl-1, position: [-0.30, 0.48, 0.08]}
  - {id: onion-1, category: onion, position: [0.10, 0.55, 0.04]}
  - {id: shaker-1, category: salt shaker, position: [0.35, 0.65, 0.04]}
  - {id: grinder-1, category: pepper grinder, position: [0.42, 0.65, 0.08]}
  - {id: towel-1, category: tea towel, position: [-0.45, 0.20, 0.01]}
