name: r7a-non-native-bedside
batch: "reading-r7a"
style: "non-native"
description: >
  My night table: a lamp with the shade yellow, a alarm clock which is not working since one week, my glasses inside their case, and the book I am reading now, it is from Murakami.
  Also there is glass of water and two pills for the morning, white.
requests:
  - text: can you bring my glasses
    targets: [glasses-1]
  - text: the book
    targets: [book-1]
  - text: one pill
    targets: [pill-1, pill-2]
  - text: the water please
    targets: [glass-1]
  - text: my phone
    targets: []
objects:
  - id: lamp-1
    category: lamp
    shade: yellow
    position: [-0.15, 0.30, 0.20]
  - id: clock-1
    category: alarm clock
    state: not working
    position: [0.10, 0.30, 0.05]
  - id: case-1
    category: glasses case
    position: [0.10, 0.12, 0.02]
  - id: glasses-1
    category: glasses
    position: [0.10, 0.12, 0.02]
    in: case-1
  - id: book-1
    category: book
    author: murakami
    position: [-0.10, 0.10, 0.02]
  - id: glass-1
    category: glass
    contents: water
    position: [0.20, 0.20, 0.06]
  - id: pill-1
    category: pill
    color: white
    position: [0.22, 0.08, 0.003]
  - id: pill-2
    category: pill
    color: white
    position: [0.24, 0.09, 0.003]
