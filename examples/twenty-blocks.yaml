name: twenty-blocks
description: >
  Twenty identical red blocks stand in a line on the table, from left to right.
requests:
  - text: give me a block
    targets: [block-01, block-02, block-03, block-04, block-05, block-06, block-07, block-08, block-09, block-10, block-11, block-12, block-13, block-14, block-15, block-16, block-17, block-18, block-19, block-20]
objects:
  - {id: block-01, category: block, position: [-0.475, 0.40, 0.02], color: red}
  - {id: block-02, category: block, position: [-0.425, 0.40, 0.02], color: red}
  - {id: block-03, category: block, position: [-0.375, 0.40, 0.02], color: red}
  - {id: block-04, category: block, position: [-0.325, 0.40, 0.02], color: red}
  - {id: block-05, category: block, position: [-0.275, 0.40, 0.02], color: red}
  - {id: block-06, category: block, position: [-0.225, 0.40, 0.02], color: red}
  - {id: block-07, category: block, position: [-0.175, 0.40, 0.02], color: red}
  - {id: block-08, category: block, position: [-0.125, 0.40, 0.02], color: red}
  - {id: block-09, category: block, position: [-0.075, 0.40, 0.02], color: red}
  - {id: block-10, category: block, position: [-0.025, 0.40, 0.02], color: red}
  - {id: block-11, category: block, position: [0.025, 0.40, 0.02], color: red}
  - {id: block-12, category: block, position: [0.075, 0.40, 0.02], color: red}
  - {id: block-13, category: block, position: [0.125, 0.40, 0.02], color: red}
  - {id: block-14, category: block, position: [0.175, 0.40, 0.02], color: red}
  - {id: block-15, category: block, position: [0.225, 0.40, 0.02], color: red}
  - {id: block-16, category: block, position: [0.275, 0.40, 0.02], color: red}
  - {id: block-17, category: block, position: [0.325, 0.40, 0.02], color: red}
  - {id: block-18, category: block, position: [0.375, 0.40, 0.02], color: red}
  - {id: block-19, category: block, position: [0.425, 0.40, 0.02], color: red}
  - {id: block-20, category: block, position: [0.475, 0.40, 0.02], color: red}
