name: r7a-stacks-piles-blocks
batch: "reading-r7a"
style: "stacks-piles"
description: >
  Lily built a tower of wooden blocks on the play table; from the bottom up it goes red, red, yellow, blue, and then a green triangle on top as the roof.
  Beside the tower two Lego bricks are stuck together, a black one on a white one.
  At the back, her teddy bear is sitting on a folded pink blanket.
requests:
  - text: a red block
    targets: [block-1, block-2]
  - text: the block on the top
    targets: [block-5]
  - text: give me the yellow one
    targets: [block-3]
  - text: the white Lego
    targets: [brick-1]
  - text: the blanket
    targets: [blanket-1]
  - text: teddy
    targets: [teddy-1]
objects:
  - id: block-1
    category: block
    material: wooden
    color: red
    position: [-0.10, 0.35, 0.025]
  - id: block-2
    category: block
    material: wooden
    color: red
    position: [-0.10, 0.35, 0.075]
    rests_on: block-1
  - id: block-3
    category: block
    material: wooden
    color: yellow
    position: [-0.10, 0.35, 0.125]
    rests_on: block-2
  - id: block-4
    category: block
    material: wooden
    color: blue
    position: [-0.10, 0.35, 0.175]
    rests_on: block-3
  - id: block-5
    category: block
    material: wooden
    color: green
    shape: triangle
    position: [-0.10, 0.35, 0.22]
    rests_on: block-4
  - id: brick-1
    category: lego brick
    color: white
    position: [0.10, 0.33, 0.01]
  - id: brick-2
    category: lego brick
    color: black
    position: [0.10, 0.33, 0.03]
    rests_on: brick-1
  - id: blanket-1
    category: blanket
    color: pink
    state: folded
    position: [0.00, 0.65, 0.02]
  - id: teddy-1
    category: teddy bear
    position: [0.00, 0.65, 0.12]
    rests_on: blanket-1
