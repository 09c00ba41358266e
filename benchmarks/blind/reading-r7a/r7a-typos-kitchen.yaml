name: r7a-typos-kitchen
batch: "reading-r7a"
style: "typos"
description: >
  Theres a cuting board in the midle with half an onoin on it and a kinfe.
  To the rigth are two mugs, the blue one is emtpy and the otehr one has cofee in it.
  Loaf of bred at the back, and the butter dish with it's lid on.
  Also a spatual over on the left by the stove.
requests:
  - text: the coffee
    targets: [mug-2]
  - text: a mug
    targets: [mug-1, mug-2]
  - text: the knife
    targets: [knife-1]
  - text: the bread
    targets: [bread-1]
  - text: can you get me the butter dish
    targets: [dish-1]
  - text: spatula please
    targets: [spatula-1]
objects:
  - id: board-1
    category: cutting board
    position: [0.00, 0.35, 0.01]
  - id: onion-1
    category: onion
    state: half
    position: [-0.05, 0.35, 0.04]
    rests_on: board-1
  - id: knife-1
    category: knife
    position: [0.07, 0.33, 0.025]
    rests_on: board-1
  - id: mug-1
    category: mug
    color: blue
    state: empty
    position: [0.35, 0.30, 0.05]
  - id: mug-2
    category: mug
    contents: coffee
    position: [0.48, 0.32, 0.05]
  - id: bread-1
    category: bread
    kind: loaf
    position: [0.05, 0.68, 0.06]
  - id: dish-1
    category: butter dish
    position: [0.30, 0.65, 0.02]
  - id: lid-1
    category: lid
    position: [0.30, 0.65, 0.05]
    rests_on: dish-1
  - id: spatula-1
    category: spatula
    position: [-0.45, 0.30, 0.01]
