name: r14b-stacks-piles-blocks
batch: "reading-r14b"
style: "stacks-piles"
description: >-
  On the play table in the kids' room there are three towers of wooden blocks.
  The left tower is four blocks, from the bottom up red, yellow, red, blue. The
  middle one is only two blocks high and both of them are green. The right tower
  has a blue block at the bottom, then a yellow one, and a little wooden horse
  balanced on top instead of a block. The empty block box is behind the towers.
requests:
  - text: a red block
    targets: [block-1, block-3]
  - text: the top block of the left tower
    targets: [block-4]
  - text: a blue block
    targets: [block-4, block-7]
  - text: the horse
    targets: [horse-1]
  - text: one of the green blocks
    targets: [block-5, block-6]
  - text: the yellow block in the right tower
    targets: [block-8]
  - text: a purple block
    targets: []
objects:
  - id: block-1
    category: block
    position: [-0.30, 0.30, 0.025]
    material: wooden
    color: red
  - id: block-2
    category: block
    position: [-0.30, 0.30, 0.075]
    rests_on: block-1
    material: wooden
    color: yellow
  - id: block-3
    category: block
    position: [-0.30, 0.30, 0.125]
    rests_on: block-2
    material: wooden
    color: red
  - id: block-4
    category: block
    position: [-0.30, 0.30, 0.175]
    rests_on: block-3
    material: wooden
    color: blue
  - id: block-5
    category: block
    position: [0.00, 0.30, 0.025]
    material: wooden
    color: green
  - id: block-6
    category: block
    position: [0.00, 0.30, 0.075]
    rests_on: block-5
    material: wooden
    color: green
  - id: block-7
    category: block
    position: [0.30, 0.30, 0.025]
    material: wooden
    color: blue
  - id: block-8
    category: block
    position: [0.30, 0.30, 0.075]
    rests_on: block-7
    material: wooden
    color: yellow
  - id: horse-1
    category: horse
    position: [0.30, 0.30, 0.13]
    rests_on: block-8
    material: wooden
    size: little
  - id: box-1
    category: box
    position: [0.00, 0.65, 0.08]
    state: empty
