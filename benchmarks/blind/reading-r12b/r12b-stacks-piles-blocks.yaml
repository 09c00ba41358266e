name: r12b-stacks-piles-blocks
batch: "reading-r12b"
style: "stacks-piles"
description: >
  On the play table there's a tower of wooden blocks five high; from the bottom
  up they go red, yellow, red, blue, green. Right next to it is a shorter tower,
  just two yellow blocks with a little rubber duck perched on top. In front of
  the towers there's a messy little pile of three puzzle pieces.
requests:
  - text: a red block
    targets: [block-1, block-3]
  - text: the blue block
    targets: [block-4]
  - text: a yellow block
    targets: [block-2, block-6, block-7]
  - text: the block at the top of the tall tower
    targets: [block-5]
  - text: the duck
    targets: [duck-1]
  - text: a puzzle piece
    targets: [piece-1, piece-2, piece-3]
objects:
  - id: block-1
    category: block
    position: [-0.1, 0.4, 0.025]
    material: wooden
    color: red
  - id: block-2
    category: block
    position: [-0.1, 0.4, 0.075]
    rests_on: block-1
    material: wooden
    color: yellow
  - id: block-3
    category: block
    position: [-0.1, 0.4, 0.125]
    rests_on: block-2
    material: wooden
    color: red
  - id: block-4
    category: block
    position: [-0.1, 0.4, 0.175]
    rests_on: block-3
    material: wooden
    color: blue
  - id: block-5
    category: block
    position: [-0.1, 0.4, 0.225]
    rests_on: block-4
    material: wooden
    color: green
  - id: block-6
    category: block
    position: [0.0, 0.4, 0.025]
    color: yellow
  - id: block-7
    category: block
    position: [0.0, 0.4, 0.075]
    rests_on: block-6
    color: yellow
  - id: duck-1
    category: rubber duck
    position: [0.0, 0.4, 0.125]
    rests_on: block-7
    size: little
  - id: piece-1
    category: puzzle piece
    position: [-0.05, 0.2, 0.002]
  - id: piece-2
    category: puzzle piece
    position: [-0.04, 0.21, 0.005]
    rests_on: piece-1
  - id: piece-3
    category: puzzle piece
    position: [-0.06, 0.2, 0.008]
    rests_on: [piece-1, piece-2]
