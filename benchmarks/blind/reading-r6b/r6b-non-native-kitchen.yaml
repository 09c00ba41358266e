name: r6b-non-native-kitchen
batch: "reading-r6b"
style: "non-native"
description: >
  In kitchen table we have: one big pot with the lid, inside are four eggs for
  boiling, but water not yet. Beside of pot, on left, is cutting board and on
  him two onions, one is red, other is white, and also knife. Bottle of olive
  oil is standing in back. Also there is salt, in small bowl, right side.
  Tomatoes three, they are in front, one is very soft, I think is bad already.
requests:
  - text: an egg
    targets: [egg-1, egg-2, egg-3, egg-4]
  - text: the red onion
    targets: [onion-1]
  - text: take the lid
    targets: [lid-1]
  - text: a good tomato
    targets: [tomato-1, tomato-2]
  - text: the salt
    targets: [bowl-1]
  - text: the cutting board
    targets: [board-1]
objects:
  - id: pot-1
    category: pot
    position: [0.10, 0.40, 0.10]
    size: big
  - id: lid-1
    category: lid
    position: [0.10, 0.40, 0.21]
    rests_on: pot-1
  - id: egg-1
    category: egg
    position: [0.07, 0.38, 0.03]
    in: pot-1
  - id: egg-2
    category: egg
    position: [0.13, 0.38, 0.03]
    in: pot-1
  - id: egg-3
    category: egg
    position: [0.07, 0.43, 0.03]
    in: pot-1
  - id: egg-4
    category: egg
    position: [0.13, 0.43, 0.03]
    in: pot-1
  - id: board-1
    category: cutting board
    position: [-0.30, 0.35, 0.01]
  - id: onion-1
    category: onion
    position: [-0.34, 0.38, 0.05]
    rests_on: board-1
    color: red
  - id: onion-2
    category: onion
    position: [-0.26, 0.38, 0.05]
    rests_on: board-1
    color: white
  - id: knife-1
    category: knife
    position: [-0.30, 0.30, 0.025]
    rests_on: board-1
  - id: bottle-1
    category: bottle
    position: [0.00, 0.65, 0.12]
    contents: olive oil
  - id: bowl-1
    category: bowl
    position: [0.38, 0.45, 0.02]
    size: small
    contents: salt
  - id: tomato-1
    category: tomato
    position: [-0.10, 0.10, 0.03]
  - id: tomato-2
    category: tomato
    position: [0.00, 0.10, 0.03]
  - id: tomato-3
    category: tomato
    position: [0.10, 0.10, 0.03]
    state: soft
