name: r13b-non-native-kitchen
batch: "reading-r13b"
style: "non-native"
description: >
  In kitchen table we have the cutting board of wood, and on it is lying one knife
  and some tomato, three. Left from board stand bottle of olive oil and the salt in
  glass jar. Behind of everything is pot with the cover, inside is rice from
  yesterday. There is also two onion near to pot, one red one white.
requests:
  - text: the knife please
    targets: [knife-1]
  - text: a tomato
    targets: [tomato-1, tomato-2, tomato-3]
  - text: the red onion
    targets: [onion-1]
  - text: an onion
    targets: [onion-1, onion-2]
  - text: the rice
    targets: [pot-1]
  - text: pass the olive oil
    targets: [bottle-1]
  - text: the salt
    targets: [jar-1]
objects:
  - id: board-1
    category: cutting board
    position: [0.10, 0.25, 0.01]
    material: wood
  - id: knife-1
    category: knife
    position: [0.05, 0.22, 0.025]
    rests_on: board-1
  - id: tomato-1
    category: tomato
    position: [0.15, 0.28, 0.05]
    rests_on: board-1
  - id: tomato-2
    category: tomato
    position: [0.20, 0.25, 0.05]
    rests_on: board-1
  - id: tomato-3
    category: tomato
    position: [0.18, 0.31, 0.05]
    rests_on: board-1
  - id: bottle-1
    category: bottle
    position: [-0.25, 0.28, 0.14]
    contents: olive oil
  - id: jar-1
    category: jar
    position: [-0.35, 0.22, 0.04]
    material: glass
    contents: salt
  - id: pot-1
    category: pot
    position: [0.05, 0.60, 0.08]
    contents: rice
  - id: lid-1
    category: lid
    position: [0.05, 0.60, 0.17]
    rests_on: pot-1
  - id: onion-1
    category: onion
    position: [0.30, 0.58, 0.04]
    color: red
  - id: onion-2
    category: onion
    position: [0.36, 0.62, 0.04]
    color: white
