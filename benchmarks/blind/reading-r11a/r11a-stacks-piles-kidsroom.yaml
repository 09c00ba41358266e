name: r11a-stacks-piles-kidsroom
batch: "reading-r11a"
style: "stacks-piles"
description: >
  Sam's play table. He built a tower of wooden blocks that goes, from the bottom, red,
  yellow, red, blue, green. Beside it is a shorter tower of two: a big blue cube with a
  little yellow triangle balanced on top. On the left there's a pile of three picture
  books and his teddy bear is sitting on top of the pile. His toy car is under the
  table, not on it.
requests:
  - text: "the top block of the tall tower"
    targets: [block-5]
  - text: "a red block"
    targets: [block-1, block-3]
  - text: "a blue block"
    targets: [block-4, block-6]
  - text: "the little triangle"
    targets: [block-7]
  - text: "the teddy"
    targets: [teddy-1]
  - text: "a picture book"
    targets: [book-1, book-2, book-3]
  - text: "Sam's toy car"
    targets: []
objects:
  - id: block-1
    category: block
    position: [0.1, 0.4, 0.025]
    material: wooden
    color: red
  - id: block-2
    category: block
    position: [0.1, 0.4, 0.075]
    rests_on: block-1
    material: wooden
    color: yellow
  - id: block-3
    category: block
    position: [0.1, 0.4, 0.125]
    rests_on: block-2
    material: wooden
    color: red
  - id: block-4
    category: block
    position: [0.1, 0.4, 0.175]
    rests_on: block-3
    material: wooden
    color: blue
  - id: block-5
    category: block
    position: [0.1, 0.4, 0.225]
    rests_on: block-4
    material: wooden
    color: green
  - id: block-6
    category: block
    position: [0.3, 0.4, 0.04]
    color: blue
    shape: cube
    size: 2
  - id: block-7
    category: block
    position: [0.3, 0.4, 0.1]
    rests_on: block-6
    color: yellow
    shape: triangle
    size: 1
  - id: book-1
    category: book
    position: [-0.35, 0.35, 0.005]
    kind: picture
  - id: book-2
    category: book
    position: [-0.35, 0.35, 0.015]
    rests_on: book-1
    kind: picture
  - id: book-3
    category: book
    position: [-0.35, 0.35, 0.025]
    rests_on: book-2
    kind: picture
  - id: teddy-1
    category: teddy bear
    position: [-0.35, 0.35, 0.11]
    rests_on: book-3
