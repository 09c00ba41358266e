name: r8b-rows-grids-lab
batch: "reading-r8b"
style: "rows-grids"
description: >
  The rack at the front of the bench holds test tubes in two rows of five
  slots. Back row, left to right, all clear except the fourth, which is blue.
  Front row: yellow, yellow, an empty slot, green, clear. The second tube in
  the front row has a cork in it. Behind the rack is a line of three flasks,
  and the middle flask is the biggest.
requests:
  - text: the blue test tube
    targets: [tube-b4]
  - text: the tube with the cork
    targets: [tube-f2]
  - text: a yellow tube
    targets: [tube-f1, tube-f2]
  - text: a clear one
    targets: [tube-b1, tube-b2, tube-b3, tube-b5, tube-f5]
  - text: the last tube in the front row
    targets: [tube-f5]
  - text: the biggest flask
    targets: [flask-2]
objects:
  - id: rack-1
    category: rack
    position: [0.0, 0.2, 0.05]
  - id: tube-b1
    category: test tube
    color: clear
    in: rack-1
    position: [-0.1, 0.23, 0.06]
  - id: tube-b2
    category: test tube
    color: clear
    in: rack-1
    position: [-0.05, 0.23, 0.06]
  - id: tube-b3
    category: test tube
    color: clear
    in: rack-1
    position: [0.0, 0.23, 0.06]
  - id: tube-b4
    category: test tube
    color: blue
    in: rack-1
    position: [0.05, 0.23, 0.06]
  - id: tube-b5
    category: test tube
    color: clear
    in: rack-1
    position: [0.1, 0.23, 0.06]
  - id: tube-f1
    category: test tube
    color: yellow
    in: rack-1
    position: [-0.1, 0.17, 0.06]
  - id: tube-f2
    category: test tube
    color: yellow
    state: corked
    in: rack-1
    position: [-0.05, 0.17, 0.06]
  - id: tube-f4
    category: test tube
    color: green
    in: rack-1
    position: [0.05, 0.17, 0.06]
  - id: tube-f5
    category: test tube
    color: clear
    in: rack-1
    position: [0.1, 0.17, 0.06]
  - id: flask-1
    category: flask
    size: 1
    position: [-0.2, 0.45, 0.08]
  - id: flask-2
    category: flask
    size: 2
    position: [0.0, 0.45, 0.08]
  - id: flask-3
    category: flask
    size: 1
    position: [0.2, 0.45, 0.08]
