name: r11b-terse-list-kitchen
batch: "reading-r11b"
style: "terse-list"
description: >
  Cutting board, chef's knife, three lemons, an onion, garlic,
  salt shaker, pepper grinder, wooden spoon. Glass bowl, empty.
requests:
  - text: grab me a lemon
    targets: [lemon-1, lemon-2, lemon-3]
  - text: something to season this with
    targets: [shaker-1, grinder-1]
  - text: the knife
    targets: [knife-1]
  - text: I need the bowl
    targets: [bowl-1]
  - text: pass the wooden spoon
    targets: [spoon-1]
  - text: the garlic
    targets: [garlic-1]
objects:
  - {id: board-1, category: cutting board, position: [0.0, 0.25, 0.01]}
  - {id: knife-1, category: knife, position: [0.22, 0.12, 0.01], kind: chef's knife}
  - {id: lemon-1, category: lemon, position: [-0.35, 0.3, 0.03]}
  - {id: lemon-2, category: lemon, position: [-0.29, 0.33, 0.03]}
  - {id: lemon-3, category: lemon, position: [-0.32, 0.38, 0.03]}
  - {id: onion-1, category: onion, position: [0.3, 0.35, 0.035]}
  - {id: garlic-1, category: garlic, position: [0.36, 0.3, 0.025]}
  - {id: shaker-1, category: salt shaker, position: [0.5, 0.5, 0.045]}
  - {id: grinder-1, category: pepper grinder, position: [0.56, 0.5, 0.08]}
  - {id: spoon-1, category: spoon, position: [-0.15, 0.1, 0.01], material: wooden}
  - {id: bowl-1, category: bowl, position: [-0.45, 0.55, 0.05], material: glass, state: empty}
