name: r10a-non-native-kitchen
batch: "reading-r10a"
style: "non-native"
description: >
  On the table is big pot with lid, inside is soup, still warm. Beside of the pot, in right
  side, there is two onion and one knife very sharp, please be careful with him. Cutting
  board of wood is in front. Also is bottle of olive oil behind the pot, and the salt in a
  small grinder next to oil.
requests:
  - text: bring the pot with soup
    targets: [pot-1]
  - text: one onion please
    targets: [onion-1, onion-2]
  - text: pass the olive oil
    targets: [bottle-1]
  - text: the lid
    targets: [lid-1]
  - text: salt
    targets: [grinder-1]
  - text: the knife, carefully
    targets: [knife-1]
objects:
  - id: pot-1
    category: pot
    position: [-0.2, 0.45, 0.1]
    contents: soup
    state: warm
  - id: lid-1
    category: lid
    position: [-0.2, 0.45, 0.2]
    rests_on: pot-1
  - id: onion-1
    category: onion
    position: [0.08, 0.45, 0.04]
  - id: onion-2
    category: onion
    position: [0.15, 0.45, 0.04]
  - id: knife-1
    category: knife
    position: [0.25, 0.4, 0.01]
    state: sharp
  - id: board-1
    category: cutting board
    position: [-0.05, 0.15, 0.01]
    material: wood
  - id: bottle-1
    category: bottle
    position: [-0.2, 0.7, 0.12]
    contents: olive oil
  - id: grinder-1
    category: grinder
    position: [-0.05, 0.7, 0.06]
    contents: salt
