name: r4a-stacks-piles-kids-blocks
batch: "reading-r4a"
style: "stacks-piles"
description: >
  Two towers of wooden blocks on the play table. The tall one on the left,
  bottom to top: red, yellow, green, blue, red, with a little orange triangle
  on top as a roof. The short tower is only three blocks, two yellow ones with
  a purple one on top. On the right, a pile of three picture books, the top one
  is the one about the duck, and a toy car parked on top of the pile.
requests:
  - text: "a red block"
    targets: [block-1, block-5]
  - text: "the purple block"
    targets: [block-8]
  - text: "the triangle"
    targets: [block-6]
  - text: "the duck book"
    targets: [book-3]
  - text: "a yellow block"
    targets: [block-2, block-7, block-9]
  - text: "the bottom block of the tall tower"
    targets: [block-1]
  - text: "the toy car"
    targets: [car-1]
objects:
  - id: block-1
    category: block
    position: [-0.25, 0.45, 0.02]
    material: wooden
    color: red
  - id: block-2
    category: block
    position: [-0.25, 0.45, 0.06]
    rests_on: block-1
    material: wooden
    color: yellow
  - id: block-3
    category: block
    position: [-0.25, 0.45, 0.1]
    rests_on: block-2
    material: wooden
    color: green
  - id: block-4
    category: block
    position: [-0.25, 0.45, 0.14]
    rests_on: block-3
    material: wooden
    color: blue
  - id: block-5
    category: block
    position: [-0.25, 0.45, 0.18]
    rests_on: block-4
    material: wooden
    color: red
  - id: block-6
    category: block
    position: [-0.25, 0.45, 0.215]
    rests_on: block-5
    material: wooden
    color: orange
    shape: triangle
  - id: block-7
    category: block
    position: [0.05, 0.45, 0.02]
    material: wooden
    color: yellow
  - id: block-8
    category: block
    position: [0.05, 0.45, 0.1]
    rests_on: block-9
    material: wooden
    color: purple
  - id: block-9
    category: block
    position: [0.05, 0.45, 0.06]
    rests_on: block-7
    material: wooden
    color: yellow
  - id: book-1
    category: book
    position: [0.4, 0.4, 0.01]
    kind: picture
  - id: book-2
    category: book
    position: [0.4, 0.4, 0.025]
    rests_on: book-1
    kind: picture
  - id: book-3
    category: book
    position: [0.4, 0.4, 0.04]
    rests_on: book-2
    kind: picture
    subject: duck
  - id: car-1
    category: toy car
    position: [0.4, 0.4, 0.065]
    rests_on: book-3
