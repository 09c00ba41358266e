name: r13a-stacks-piles-playroom
batch: "reading-r13a"
style: "stacks-piles"
description: >
  Playroom table. A tower of wooden blocks five high, from the bottom up: red,
  blue, yellow, blue, green, with a little plastic dinosaur balanced on the very
  top. Beside it a stack of three puzzle boxes, biggest at the bottom and
  smallest on top. One loose yellow block near the front.
requests:
  - text: "a blue block"
    targets: [block-2, block-4]
  - text: "a yellow block"
    targets: [block-3, block-6]
  - text: "the dinosaur"
    targets: [dinosaur-1]
  - text: "the biggest puzzle box"
    targets: [box-1]
  - text: "the top block of the tower"
    targets: [block-5]
  - text: "the second block from the bottom"
    targets: [block-2]
objects:
  - id: block-1
    category: block
    position: [-0.20, 0.40, 0.025]
    material: wooden
    color: red
  - id: block-2
    category: block
    position: [-0.20, 0.40, 0.075]
    rests_on: block-1
    material: wooden
    color: blue
  - id: block-3
    category: block
    position: [-0.20, 0.40, 0.125]
    rests_on: block-2
    material: wooden
    color: yellow
  - id: block-4
    category: block
    position: [-0.20, 0.40, 0.175]
    rests_on: block-3
    material: wooden
    color: blue
  - id: block-5
    category: block
    position: [-0.20, 0.40, 0.225]
    rests_on: block-4
    material: wooden
    color: green
  - id: dinosaur-1
    category: dinosaur
    position: [-0.20, 0.40, 0.27]
    rests_on: block-5
    material: plastic
    size: little
  - id: box-1
    category: puzzle box
    position: [0.20, 0.45, 0.03]
    size: 3
  - id: box-2
    category: puzzle box
    position: [0.20, 0.45, 0.09]
    rests_on: box-1
    size: 2
  - id: box-3
    category: puzzle box
    position: [0.20, 0.45, 0.15]
    rests_on: box-2
    size: 1
  - id: block-6
    category: block
    position: [0.00, 0.12, 0.025]
    color: yellow
    state: loose
