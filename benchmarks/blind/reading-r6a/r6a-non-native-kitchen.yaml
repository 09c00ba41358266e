name: r6a-non-native-kitchen
batch: "reading-r6a"
style: "non-native"
description: >
  In kitchen table is one big pot with soup, the lid is on it. Please not touch the pot, it is
  still hot. There are bread on the wood board, I think half of baguette. Three tomato are in the
  small bowl, one of them is not ripe, still green. Two spoons lying near of pot. Also bottle of
  olive oil and the salt.
requests:
  - text: "the soup"
    targets: [pot-1]
  - text: "the green tomato"
    targets: [tomato-3]
  - text: "a ripe tomato"
    targets: [tomato-1, tomato-2]
  - text: "a tomato"
    targets: [tomato-1, tomato-2, tomato-3]
  - text: "the olive oil"
    targets: [bottle-1]
  - text: "the lid"
    targets: [lid-1]
  - text: "a spoon"
    targets: [spoon-1, spoon-2]
objects:
  - id: pot-1
    category: pot
    position: [-0.2, 0.5, 0.1]
    size: big
    contents: soup
    state: hot
  - id: lid-1
    category: lid
    position: [-0.2, 0.5, 0.21]
    rests_on: pot-1
  - id: board-1
    category: board
    position: [0.2, 0.3, 0.01]
    material: wood
  - id: baguette-1
    category: baguette
    position: [0.2, 0.3, 0.04]
    rests_on: board-1
    state: half
  - id: bowl-1
    category: bowl
    position: [0.35, 0.55, 0.04]
    size: small
  - id: tomato-1
    category: tomato
    position: [0.33, 0.55, 0.04]
    in: bowl-1
  - id: tomato-2
    category: tomato
    position: [0.37, 0.56, 0.04]
    in: bowl-1
  - id: tomato-3
    category: tomato
    position: [0.35, 0.52, 0.07]
    in: bowl-1
    color: green
    state: not ripe
  - id: spoon-1
    category: spoon
    position: [-0.02, 0.45, 0.01]
  - id: spoon-2
    category: spoon
    position: [0.0, 0.52, 0.01]
  - id: bottle-1
    category: bottle
    position: [0.45, 0.7, 0.12]
    contents: olive oil
  - id: salt-1
    category: salt shaker
    position: [0.35, 0.72, 0.04]
