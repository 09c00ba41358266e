name: r4a-non-native-kitchen
batch: "reading-r4a"
style: "non-native"
description: >
  In kitchen table is a big pot with the lid, inside is soup from yesterday. The
  ladle is lying on the lid of pot. Beside of pot there are three onions, two is
  red and one is white, and one knife. Also bread, half of loaf, on wooden board.
  Salt is in small bowl. Bottle of vinegar, I think it is apple vinegar.
requests:
  - text: "the soup"
    targets: [pot-1]
  - text: "a red onion"
    targets: [onion-1, onion-2]
  - text: "an onion"
    targets: [onion-1, onion-2, onion-3]
  - text: "take the lid"
    targets: [lid-1]
  - text: "the vinegar"
    targets: [bottle-1]
  - text: "some bread"
    targets: [bread-1]
objects:
  - id: pot-1
    category: pot
    position: [0.0, 0.5, 0.1]
    contents: soup
  - id: lid-1
    category: lid
    position: [0.0, 0.5, 0.2]
    rests_on: pot-1
  - id: ladle-1
    category: ladle
    position: [0.0, 0.5, 0.22]
    rests_on: lid-1
  - id: onion-1
    category: onion
    position: [0.25, 0.4, 0.04]
    color: red
  - id: onion-2
    category: onion
    position: [0.3, 0.45, 0.04]
    color: red
  - id: onion-3
    category: onion
    position: [0.28, 0.35, 0.04]
    color: white
  - id: knife-1
    category: knife
    position: [0.35, 0.2, 0.01]
  - id: board-1
    category: board
    position: [-0.3, 0.3, 0.01]
    material: wooden
  - id: bread-1
    category: bread
    position: [-0.3, 0.3, 0.06]
    rests_on: board-1
    state: half loaf
  - id: bowl-1
    category: bowl
    position: [-0.1, 0.2, 0.03]
    contents: salt
  - id: bottle-1
    category: bottle
    position: [0.4, 0.6, 0.12]
    contents: vinegar
    kind: apple
