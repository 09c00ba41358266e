name: r12a-operator-notes-kitchen
batch: "reading-r12a"
style: "operator-notes"
description: >
  Counter, viewed from the front edge. Cutting board centred, about 0.3 m back.
  On the board: 1 knife, blade pointing right; 2 carrots; 1 onion, peeled.
  Left of the board: stock pot, lid on, containing water. Right of the board,
  front: egg carton, lid open, 3 eggs in it. Right of the board, back: bottle
  of olive oil, upright. Far left, back corner: kettle.
requests:
  - text: pass me the lid
    targets: [lid-1]
  - text: I need the stock pot
    targets: [pot-1]
  - text: an egg
    targets: [egg-1, egg-2, egg-3]
  - text: a carrot
    targets: [carrot-1, carrot-2]
  - text: the olive oil
    targets: [bottle-1]
  - text: the peeled onion
    targets: [onion-1]
objects:
  - id: board-1
    category: cutting board
    position: [0.0, 0.3, 0.01]
  - id: knife-1
    category: knife
    position: [0.0, 0.24, 0.025]
    rests_on: board-1
  - id: carrot-1
    category: carrot
    position: [-0.08, 0.34, 0.035]
    rests_on: board-1
  - id: carrot-2
    category: carrot
    position: [-0.06, 0.37, 0.035]
    rests_on: board-1
  - id: onion-1
    category: onion
    position: [0.08, 0.35, 0.055]
    rests_on: board-1
    state: peeled
  - id: pot-1
    category: stock pot
    position: [-0.35, 0.3, 0.12]
    contents: water
  - id: lid-1
    category: lid
    position: [-0.35, 0.3, 0.25]
    rests_on: pot-1
  - id: carton-1
    category: egg carton
    position: [0.32, 0.15, 0.035]
    state: open
  - id: egg-1
    category: egg
    position: [0.29, 0.14, 0.045]
    in: carton-1
  - id: egg-2
    category: egg
    position: [0.32, 0.14, 0.045]
    in: carton-1
  - id: egg-3
    category: egg
    position: [0.35, 0.16, 0.045]
    in: carton-1
  - id: bottle-1
    category: bottle
    position: [0.32, 0.55, 0.13]
    contents: olive oil
  - id: kettle-1
    category: kettle
    position: [-0.55, 0.7, 0.12]
