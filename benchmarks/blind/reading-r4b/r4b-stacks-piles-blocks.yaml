name: r4b-stacks-piles-blocks
batch: "reading-r4b"
style: "stacks-piles"
description: >
  Building blocks all over the play table. In the middle is the tall tower, five
  blocks, from the bottom up: red, yellow, red, blue, and a green one with a little
  wooden man standing on it. To the right of it there's a shorter tower: two yellow
  blocks with a red triangle roof on top. Three loose blocks are lying on the left,
  all blue. And the plastic bucket they came in is at the back, upside down.
requests:
  - text: the bottom block of the tall tower
    targets: [block-1]
  - text: a blue block
    targets: [block-4, block-8, block-9, block-10]
  - text: the green block
    targets: [block-5]
  - text: the little wooden man
    targets: [figure-1]
  - text: the roof
    targets: [roof-1]
  - text: a yellow block
    targets: [block-2, block-6, block-7]
  - text: the bucket
    targets: [bucket-1]
objects:
  - {id: block-1, category: block, color: red, position: [0.0, 0.40, 0.025]}
  - {id: block-2, category: block, color: yellow, rests_on: block-1, position: [0.0, 0.40, 0.075]}
  - {id: block-3, category: block, color: red, rests_on: block-2, position: [0.0, 0.40, 0.125]}
  - {id: block-4, category: block, color: blue, rests_on: block-3, position: [0.0, 0.40, 0.175]}
  - {id: block-5, category: block, color: green, rests_on: block-4, position: [0.0, 0.40, 0.225]}
  - {id: figure-1, category: figure, material: wooden, size: little, rests_on: block-5, position: [0.0, 0.40, 0.28]}
  - {id: block-6, category: block, color: yellow, position: [0.20, 0.40, 0.025]}
  - {id: block-7, category: block, color: yellow, rests_on: block-6, position: [0.20, 0.40, 0.075]}
  - {id: roof-1, category: roof, color: red, shape: triangle, rests_on: block-7, position: [0.20, 0.40, 0.12]}
  - {id: block-8, category: block, color: blue, position: [-0.40, 0.30, 0.025]}
  - {id: block-9, category: block, color: blue, position: [-0.30, 0.35, 0.025]}
  - {id: block-10, category: block, color: blue, position: [-0.45, 0.45, 0.025]}
  - {id: bucket-1, category: bucket, material: plastic, state: upside down, position: [0.10, 0.70, 0.10]}
