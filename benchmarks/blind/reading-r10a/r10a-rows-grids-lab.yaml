name: r10a-rows-grids-lab
batch: "reading-r10a"
style: "rows-grids"
description: >
  A test tube rack sits in the middle of the bench with a row of six tubes in it. From left to
  right the liquids are clear, clear, pink, pink, pink, yellow. The fourth one is cracked, so
  don't use it. Behind the rack is a line of three conical flasks, smallest on the left,
  biggest on the right. Lab notebook at the front.
requests:
  - text: the cracked tube
    targets: [tube-4]
  - text: a pink one
    targets: [tube-3, tube-4, tube-5]
  - text: the yellow tube
    targets: [tube-6]
  - text: the biggest flask
    targets: [flask-3]
  - text: the third tube from the left
    targets: [tube-3]
  - text: one of the clear tubes
    targets: [tube-1, tube-2]
  - text: the middle flask
    targets: [flask-2]
objects:
  - id: rack-1
    category: test tube rack
    position: [0.0, 0.38, 0.04]
  - id: tube-1
    category: test tube
    position: [-0.125, 0.38, 0.07]
    in: rack-1
    color: clear
  - id: tube-2
    category: test tube
    position: [-0.075, 0.38, 0.07]
    in: rack-1
    color: clear
  - id: tube-3
    category: test tube
    position: [-0.025, 0.38, 0.07]
    in: rack-1
    color: pink
  - id: tube-4
    category: test tube
    position: [0.025, 0.38, 0.07]
    in: rack-1
    color: pink
    state: cracked
  - id: tube-5
    category: test tube
    position: [0.075, 0.38, 0.07]
    in: rack-1
    color: pink
  - id: tube-6
    category: test tube
    position: [0.125, 0.38, 0.07]
    in: rack-1
    color: yellow
  - id: flask-1
    category: flask
    position: [-0.2, 0.62, 0.05]
    kind: conical
    size: 1
  - id: flask-2
    category: flask
    position: [0.0, 0.62, 0.07]
    kind: conical
    size: 2
  - id: flask-3
    category: flask
    position: [0.2, 0.62, 0.09]
    kind: conical
    size: 3
  - id: notebook-1
    category: notebook
    position: [0.0, 0.12, 0.005]
    kind: lab
