name: r13b-rows-grids-lab
batch: "reading-r13b"
style: "rows-grids"
description: >
  Twelve sample vials are standing on the bench in a grid, three rows of four.
  The front row all have green caps, the middle row all have white caps, and the
  back row alternates red and white, starting with red on the left. The second
  vial in the middle row is cracked, so be careful with that one. There's a marker
  pen lying just to the right of the grid.
requests:
  - text: a vial with a white cap
    targets: [vial-b1, vial-b2, vial-b3, vial-b4, vial-c2, vial-c4]
  - text: the cracked vial
    targets: [vial-b2]
  - text: the back left vial
    targets: [vial-c1]
  - text: one with a red cap
    targets: [vial-c1, vial-c3]
  - text: the marker
    targets: [marker-1]
  - text: the front right vial
    targets: [vial-a4]
  - text: the vial with the blue cap
    targets: []
objects:
  - id: vial-a1
    category: vial
    position: [-0.12, 0.25, 0.04]
    cap: green
  - id: vial-a2
    category: vial
    position: [-0.04, 0.25, 0.04]
    cap: green
  - id: vial-a3
    category: vial
    position: [0.04, 0.25, 0.04]
    cap: green
  - id: vial-a4
    category: vial
    position: [0.12, 0.25, 0.04]
    cap: green
  - id: vial-b1
    category: vial
    position: [-0.12, 0.33, 0.04]
    cap: white
  - id: vial-b2
    category: vial
    position: [-0.04, 0.33, 0.04]
    cap: white
    state: cracked
  - id: vial-b3
    category: vial
    position: [0.04, 0.33, 0.04]
    cap: white
  - id: vial-b4
    category: vial
    position: [0.12, 0.33, 0.04]
    cap: white
  - id: vial-c1
    category: vial
    position: [-0.12, 0.41, 0.04]
    cap: red
  - id: vial-c2
    category: vial
    position: [-0.04, 0.41, 0.04]
    cap: white
  - id: vial-c3
    category: vial
    position: [0.04, 0.41, 0.04]
    cap: red
  - id: vial-c4
    category: vial
    position: [0.12, 0.41, 0.04]
    cap: white
  - id: marker-1
    category: marker
    position: [0.25, 0.33, 0.01]
