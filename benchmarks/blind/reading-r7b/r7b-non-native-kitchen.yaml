name: r7b-non-native-kitchen
batch: "reading-r7b"
style: "non-native"
description: >
  In kitchen table there are many things for cooking the soup. One big pot
  with the lid on, inside is water only. Beside of pot is cutting board, on
  board there is onion cut in half and knife. Carrots, three pieces, they are
  lying near to board. Salt is in small jar with red cap. Also wood spoon.
requests:
  - text: the pot
    targets: [pot-1]
  - text: give me a carrot
    targets: [carrot-1, carrot-2, carrot-3]
  - text: the salt
    targets: [jar-1]
  - text: the onion
    targets: [onion-1]
  - text: the knife
    targets: [knife-1]
  - text: take the lid off for me
    targets: [lid-1]
objects:
  - id: pot-1
    category: pot
    position: [-0.30, 0.50, 0.10]
    contents: water
  - id: lid-1
    category: lid
    position: [-0.30, 0.50, 0.21]
    rests_on: pot-1
  - id: board-1
    category: cutting board
    position: [0.05, 0.40, 0.01]
  - id: onion-1
    category: onion
    position: [0.02, 0.42, 0.04]
    rests_on: board-1
    state: cut in half
  - id: knife-1
    category: knife
    position: [0.10, 0.36, 0.025]
    rests_on: board-1
  - id: carrot-1
    category: carrot
    position: [0.30, 0.30, 0.015]
  - id: carrot-2
    category: carrot
    position: [0.32, 0.35, 0.015]
  - id: carrot-3
    category: carrot
    position: [0.34, 0.40, 0.015]
  - id: jar-1
    category: jar
    position: [0.40, 0.60, 0.04]
    contents: salt
    cap: red
  - id: spoon-1
    category: spoon
    position: [-0.05, 0.15, 0.01]
    material: wood
