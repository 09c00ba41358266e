name: r8b-typos-kitchen
batch: "reading-r8b"
style: "typos"
description: >
  Theres a bowl of strawberies on the kitchen table and next to it two glases
  of orange juce, one is ful and the other one is almost emtpy. The chopping
  bord has a half cut cucumbar on it and the knfie too. Also a tea towle and
  the kettel at the back.
requests:
  - text: the full glass of juice
    targets: [glass-1]
  - text: a glass
    targets: [glass-1, glass-2]
  - text: the strawberries
    targets: [bowl-1]
  - text: hand me the cucumber
    targets: [cucumber-1]
  - text: the chopping board
    targets: [board-1]
  - text: the kettle
    targets: [kettle-1]
objects:
  - id: bowl-1
    category: bowl
    contents: strawberries
    position: [-0.3, 0.35, 0.04]
  - id: glass-1
    category: glass
    contents: orange juice
    state: full
    position: [-0.12, 0.3, 0.06]
  - id: glass-2
    category: glass
    contents: orange juice
    state: almost empty
    position: [-0.05, 0.32, 0.06]
  - id: board-1
    category: chopping board
    position: [0.25, 0.25, 0.01]
  - id: cucumber-1
    category: cucumber
    state: half cut
    rests_on: board-1
    position: [0.22, 0.25, 0.04]
  - id: knife-1
    category: knife
    rests_on: board-1
    position: [0.3, 0.22, 0.025]
  - id: towel-1
    category: tea towel
    position: [0.45, 0.1, 0.01]
  - id: kettle-1
    category: kettle
    position: [0.0, 0.7, 0.12]
