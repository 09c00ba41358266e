name: r14b-non-native-kitchen
batch: "reading-r14b"
style: "non-native"
description: >-
  On kitchen table is big pot with the lid, inside is soup from yesterday. Next
  to pot there is two wooden spoon and one ladle of metal. In the front I have
  put the bread on cutting board, it is already cut in slices. Also there is
  salt and pepper, the salt is in left of pepper. White bowl for the soup, three
  of them, one on the other.
requests:
  - text: the ladle
    targets: [ladle-1]
  - text: a wooden spoon
    targets: [spoon-1, spoon-2]
  - text: bring me the pot with the soup
    targets: [pot-1]
  - text: the salt
    targets: [salt-1]
  - text: the bowl on top
    targets: [bowl-3]
  - text: one of the bowls
    targets: [bowl-1, bowl-2, bowl-3]
objects:
  - id: pot-1
    category: pot
    position: [0.00, 0.55, 0.10]
    size: big
    contents: soup
  - id: lid-1
    category: lid
    position: [0.00, 0.55, 0.20]
    rests_on: pot-1
  - id: spoon-1
    category: spoon
    position: [0.20, 0.55, 0.01]
    material: wooden
  - id: spoon-2
    category: spoon
    position: [0.25, 0.55, 0.01]
    material: wooden
  - id: ladle-1
    category: ladle
    position: [0.30, 0.50, 0.02]
    material: metal
  - id: board-1
    category: cutting board
    position: [0.00, 0.15, 0.01]
  - id: bread-1
    category: bread
    position: [0.00, 0.15, 0.06]
    rests_on: board-1
    state: sliced
  - id: salt-1
    category: salt
    position: [-0.35, 0.35, 0.04]
  - id: pepper-1
    category: pepper
    position: [-0.28, 0.35, 0.04]
  - id: bowl-1
    category: bowl
    position: [0.40, 0.20, 0.03]
    color: white
  - id: bowl-2
    category: bowl
    position: [0.40, 0.20, 0.05]
    rests_on: bowl-1
    color: white
  - id: bowl-3
    category: bowl
    position: [0.40, 0.20, 0.07]
    rests_on: bowl-2
    color: white
