name: r13a-rows-grids-lab
batch: "reading-r13a"
style: "rows-grids"
description: >
  On the lab bench there's a test tube rack with two rows of five tubes. Front
  row, left to right: clear, clear, blue, clear, red - and the second one in
  that row is cracked. The back row is all yellow except the fourth tube, which
  is empty. In front of the rack, three beakers in a line, small, medium and
  large going from left to right.
requests:
  - text: "the red tube"
    targets: [tube-f5]
  - text: "a yellow tube"
    targets: [tube-b1, tube-b2, tube-b3, tube-b5]
  - text: "the cracked one"
    targets: [tube-f2]
  - text: "the empty tube in the back row"
    targets: [tube-b4]
  - text: "the largest beaker"
    targets: [beaker-3]
  - text: "a clear tube"
    targets: [tube-f1, tube-f2, tube-f4]
  - text: "the third tube in the front row"
    targets: [tube-f3]
objects:
  - id: rack-1
    category: test tube rack
    position: [0.00, 0.50, 0.05]
  - id: tube-f1
    category: test tube
    position: [-0.1, 0.47, 0.07]
    in: rack-1
    color: clear
  - id: tube-f2
    category: test tube
    position: [-0.05, 0.47, 0.07]
    in: rack-1
    color: clear
    state: cracked
  - id: tube-f3
    category: test tube
    position: [0.0, 0.47, 0.07]
    in: rack-1
    color: blue
  - id: tube-f4
    category: test tube
    position: [0.05, 0.47, 0.07]
    in: rack-1
    color: clear
  - id: tube-f5
    category: test tube
    position: [0.1, 0.47, 0.07]
    in: rack-1
    color: red
  - id: tube-b1
    category: test tube
    position: [-0.1, 0.53, 0.07]
    in: rack-1
    color: yellow
  - id: tube-b2
    category: test tube
    position: [-0.05, 0.53, 0.07]
    in: rack-1
    color: yellow
  - id: tube-b3
    category: test tube
    position: [0.0, 0.53, 0.07]
    in: rack-1
    color: yellow
  - id: tube-b4
    category: test tube
    position: [0.05, 0.53, 0.07]
    in: rack-1
    state: empty
  - id: tube-b5
    category: test tube
    position: [0.1, 0.53, 0.07]
    in: rack-1
    color: yellow
  - id: beaker-1
    category: beaker
    position: [-0.12, 0.25, 0.03]
    size: 1
  - id: beaker-2
    category: beaker
    position: [0.00, 0.25, 0.045]
    size: 2
  - id: beaker-3
    category: beaker
    position: [0.14, 0.25, 0.06]
    size: 3
