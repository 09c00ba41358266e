name: block-towers
description: >
  Three towers of three blocks each stand side by side: a red tower on the left, a green
  tower in the middle and a blue tower on the right.
requests:
  - text: give me a block
    targets: [blk-00, blk-01, blk-02, blk-10, blk-11, blk-12, blk-20, blk-21, blk-22]
  - text: a green block
    targets: [blk-10, blk-11, blk-12]
objects:
  - {id: blk-00, category: block, position: [-0.15, 0.4, 0.025], color: red}
  - {id: blk-01, category: block, position: [-0.15, 0.4, 0.075], color: red, rests_on: blk-00}
  - {id: blk-02, category: block, position: [-0.15, 0.4, 0.125], color: red, rests_on: blk-01}
  - {id: blk-10, category: block, position: [0.0, 0.4, 0.025], color: green}
  - {id: blk-11, category: block, position: [0.0, 0.4, 0.075], color: green, rests_on: blk-10}
  - {id: blk-12, category: block, position: [0.0, 0.4, 0.125], color: green, rests_on: blk-11}
  - {id: blk-20, category: block, position: [0.15, 0.4, 0.025], color: blue}
  - {id: blk-21, category: block, position: [0.15, 0.4, 0.075], color: blue, rests_on: blk-20}
  - {id: blk-22, category: block, position: [0.15, 0.4, 0.125], color: blue, rests_on: blk-21}
