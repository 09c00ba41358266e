name: r14a-non-native-soup
batch: "reading-r14a"
style: "non-native"
description: >
  In kitchen, on table is many vegetable for the soup. Three carrot, one big
  onion and two small, and potatoes inside a plastic bag. The knife is lying
  on cutting board, it is very sharp, be careful please. Pot is at right side
  with the cover on, inside is only water. Salt and pepper shakers are
  standing together in back.
requests:
  - text: an onion
    targets: [onion-1, onion-2, onion-3]
  - text: the big onion
    targets: [onion-1]
  - text: one of the small onions
    targets: [onion-2, onion-3]
  - text: bring the pot
    targets: [pot-1]
  - text: the cutting board
    targets: [board-1]
  - text: the potatoes
    targets: [bag-1]
  - text: pepper
    targets: [pepper-1]
objects:
  - id: carrot-1
    category: carrot
    position: [-0.45, 0.20, 0.015]
  - id: carrot-2
    category: carrot
    position: [-0.45, 0.25, 0.015]
  - id: carrot-3
    category: carrot
    position: [-0.45, 0.30, 0.015]
  - id: onion-1
    category: onion
    position: [-0.28, 0.22, 0.04]
    size: 2
  - id: onion-2
    category: onion
    position: [-0.20, 0.28, 0.025]
    size: 1
  - id: onion-3
    category: onion
    position: [-0.16, 0.22, 0.025]
    size: 1
  - id: bag-1
    category: bag
    position: [-0.30, 0.50, 0.06]
    material: plastic
    contents: potatoes
  - id: board-1
    category: cutting board
    position: [0.05, 0.20, 0.01]
  - id: knife-1
    category: knife
    position: [0.05, 0.20, 0.025]
    rests_on: board-1
    state: sharp
  - id: pot-1
    category: pot
    position: [0.38, 0.35, 0.10]
    contents: water
  - id: lid-1
    category: lid
    position: [0.38, 0.35, 0.205]
    rests_on: pot-1
  - id: salt-1
    category: salt shaker
    position: [0.0, 0.65, 0.05]
  - id: pepper-1
    category: pepper shaker
    position: [0.06, 0.65, 0.05]
