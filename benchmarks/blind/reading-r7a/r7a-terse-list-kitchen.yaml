name: r7a-terse-list-kitchen
batch: "reading-r7a"
style: "terse-list"
description: >
  Kitchen counter: mug, two spoons, bowl with three lemons, a chopping board, bread knife, salt grinder, tea towel.
requests:
  - text: pass me a spoon
    targets: [spoon-1, spoon-2]
  - text: can I have a lemon
    targets: [lemon-1, lemon-2, lemon-3]
  - text: the bread knife please
    targets: [knife-1]
  - text: grab the tea towel
    targets: [towel-1]
  - text: the bowl
    targets: [bowl-1]
objects:
  - id: mug-1
    category: mug
    position: [-0.40, 0.30, 0.05]
  - id: spoon-1
    category: spoon
    position: [-0.25, 0.15, 0.01]
  - id: spoon-2
    category: spoon
    position: [-0.20, 0.16, 0.01]
  - id: bowl-1
    category: bowl
    position: [0.05, 0.45, 0.04]
  - id: lemon-1
    category: lemon
    position: [0.02, 0.44, 0.05]
    in: bowl-1
  - id: lemon-2
    category: lemon
    position: [0.08, 0.46, 0.05]
    in: bowl-1
  - id: lemon-3
    category: lemon
    position: [0.05, 0.49, 0.06]
    in: bowl-1
  - id: board-1
    category: chopping board
    position: [0.30, 0.20, 0.01]
  - id: knife-1
    category: knife
    kind: bread
    position: [0.30, 0.32, 0.01]
  - id: grinder-1
    category: salt grinder
    position: [0.45, 0.60, 0.08]
  - id: towel-1
    category: tea towel
    position: [-0.45, 0.10, 0.01]
