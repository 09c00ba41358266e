name: r11a-terse-list-kitchen
batch: "reading-r11a"
style: "terse-list"
description: >
  Cutting board, bread knife, bowl w/ three lemons. Salt shaker, pepper grinder, tea towel, two teaspoons.
requests:
  - text: "grab me a lemon"
    targets: [lemon-1, lemon-2, lemon-3]
  - text: "the bread knife"
    targets: [knife-1]
  - text: "salt please"
    targets: [shaker-1]
  - text: "a spoon"
    targets: [teaspoon-1, teaspoon-2]
  - text: "the bowl with the lemons in it"
    targets: [bowl-1]
  - text: "the towel"
    targets: [towel-1]
objects:
  - id: board-1
    category: cutting board
    position: [0.0, 0.35, 0.01]
  - id: knife-1
    category: knife
    position: [0.18, 0.2, 0.01]
    kind: bread
  - id: bowl-1
    category: bowl
    position: [-0.3, 0.45, 0.04]
  - id: lemon-1
    category: lemon
    position: [-0.32, 0.44, 0.06]
    in: bowl-1
  - id: lemon-2
    category: lemon
    position: [-0.27, 0.46, 0.06]
    in: bowl-1
  - id: lemon-3
    category: lemon
    position: [-0.3, 0.49, 0.07]
    in: bowl-1
  - id: shaker-1
    category: salt shaker
    position: [0.35, 0.55, 0.05]
  - id: grinder-1
    category: pepper grinder
    position: [0.43, 0.55, 0.08]
  - id: towel-1
    category: tea towel
    position: [-0.42, 0.15, 0.01]
  - id: teaspoon-1
    category: teaspoon
    position: [0.3, 0.15, 0.005]
  - id: teaspoon-2
    category: teaspoon
    position: [0.34, 0.16, 0.005]
