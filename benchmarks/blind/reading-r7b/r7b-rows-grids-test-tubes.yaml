name: r7b-rows-grids-test-tubes
batch: "reading-r7b"
style: "rows-grids"
description: >
  On the left of the lab bench is a test tube rack with two rows of three
  tubes. The back row is all blue. The front row, going from left to right, is
  yellow, clear, yellow, and the leftmost front tube has a cork in it. To the
  right of the rack, three flasks stand in a line, getting bigger from left to
  right.
requests:
  - text: a blue tube
    targets: [tube-b1, tube-b2, tube-b3]
  - text: the clear test tube
    targets: [tube-f2]
  - text: the tube with the cork
    targets: [tube-f1]
  - text: the biggest flask
    targets: [flask-3]
  - text: the middle flask
    targets: [flask-2]
  - text: a yellow tube
    targets: [tube-f1, tube-f3]
objects:
  - id: rack-1
    category: test tube rack
    position: [-0.35, 0.45, 0.05]
  - id: tube-b1
    category: test tube
    position: [-0.40, 0.48, 0.07]
    in: rack-1
    color: blue
  - id: tube-b2
    category: test tube
    position: [-0.35, 0.48, 0.07]
    in: rack-1
    color: blue
  - id: tube-b3
    category: test tube
    position: [-0.30, 0.48, 0.07]
    in: rack-1
    color: blue
  - id: tube-f1
    category: test tube
    position: [-0.40, 0.42, 0.07]
    in: rack-1
    color: yellow
    state: corked
  - id: tube-f2
    category: test tube
    position: [-0.35, 0.42, 0.07]
    in: rack-1
    color: clear
  - id: tube-f3
    category: test tube
    position: [-0.30, 0.42, 0.07]
    in: rack-1
    color: yellow
  - id: flask-1
    category: flask
    position: [0.0, 0.45, 0.05]
    size: 1
  - id: flask-2
    category: flask
    position: [0.20, 0.45, 0.07]
    size: 2
  - id: flask-3
    category: flask
    position: [0.42, 0.45, 0.10]
    size: 3
