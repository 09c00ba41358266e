name: r12b-typos-kitchen
batch: "reading-r12b"
style: "typos"
description: >
  On the kichen table theres a fryng pan with two eggs in it, a spatual, a bowl
  of strawberies, a mug of tea thats gone cold, the salt and pepar, and a loaf of
  bred sitting on the bread bord.
requests:
  - text: an egg
    targets: [egg-1, egg-2]
  - text: pass the strawberries
    targets: [bowl-1]
  - text: I need the bread board
    targets: [board-1]
  - text: the spatula
    targets: [spatula-1]
  - text: the pepper
    targets: [pepper-1]
objects:
  - id: pan-1
    category: frying pan
    position: [-0.3, 0.45, 0.03]
  - id: egg-1
    category: egg
    position: [-0.33, 0.45, 0.03]
    in: pan-1
  - id: egg-2
    category: egg
    position: [-0.27, 0.45, 0.03]
    in: pan-1
  - id: spatula-1
    category: spatula
    position: [-0.1, 0.3, 0.01]
  - id: bowl-1
    category: bowl
    position: [0.1, 0.5, 0.04]
    contents: strawberries
  - id: mug-1
    category: mug
    position: [0.35, 0.2, 0.05]
    contents: tea
    state: cold
  - id: salt-1
    category: salt shaker
    position: [0.0, 0.7, 0.04]
  - id: pepper-1
    category: pepper shaker
    position: [0.06, 0.7, 0.04]
  - id: board-1
    category: bread board
    position: [0.35, 0.5, 0.01]
  - id: bread-1
    category: loaf
    position: [0.35, 0.5, 0.07]
    rests_on: board-1
    kind: bread
