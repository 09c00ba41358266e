name: r14b-non-native-garden
batch: "reading-r14b"
style: "non-native"
description: >-
  This is the table in garden, under the tree. We have jug with lemonade and
  four glass in one line, but only three is clean, the one most right is dirty,
  still lemonade inside a little. Sunglasses of my wife are on the book what she
  is reading. A flowerpot with red geranium stand in corner back left, and the
  small radio, silver colour, is near to flowerpot.
requests:
  - text: a clean glass
    targets: [glass-1, glass-2, glass-3]
  - text: the dirty glass
    targets: [glass-4]
  - text: my wife's sunglasses
    targets: [sunglasses-1]
  - text: the book she is reading
    targets: [book-1]
  - text: the lemonade jug
    targets: [jug-1]
  - text: the radio
    targets: [radio-1]
objects:
  - id: jug-1
    category: jug
    position: [0.00, 0.40, 0.10]
    contents: lemonade
  - id: glass-1
    category: glass
    position: [-0.15, 0.20, 0.06]
    state: clean
  - id: glass-2
    category: glass
    position: [-0.05, 0.20, 0.06]
    state: clean
  - id: glass-3
    category: glass
    position: [0.05, 0.20, 0.06]
    state: clean
  - id: glass-4
    category: glass
    position: [0.15, 0.20, 0.06]
    state: dirty
    contents: lemonade
  - id: book-1
    category: book
    position: [0.35, 0.30, 0.015]
    owner: wife
  - id: sunglasses-1
    category: sunglasses
    position: [0.35, 0.30, 0.04]
    rests_on: book-1
    owner: wife
  - id: flowerpot-1
    category: flowerpot
    position: [-0.45, 0.70, 0.10]
    contents: red geranium
  - id: radio-1
    category: radio
    position: [-0.30, 0.65, 0.06]
    size: small
    color: silver
