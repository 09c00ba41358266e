name: r6b-containers-sewing
batch: "reading-r6b"
style: "containers"
description: >
  The sewing table has a wicker basket at the back with two spools of thread in
  it, one red and one white, plus a tomato pincushion. Next to the basket is a
  jar of buttons and an old biscuit tin with its lid on; inside the tin are a
  smaller box of pins and a tape measure. There's a mug holding three pencils
  near the front, and the fabric scissors are lying loose on the right.
requests:
  - text: the red thread
    targets: [spool-1]
  - text: a spool of thread
    targets: [spool-1, spool-2]
  - text: the pins
    targets: [box-1]
  - text: the tape measure
    targets: [tape-1]
  - text: a pencil
    targets: [pencil-1, pencil-2, pencil-3]
  - text: the buttons
    targets: [jar-1]
  - text: a thimble
    targets: []
objects:
  - id: basket-1
    category: basket
    position: [-0.25, 0.55, 0.08]
    material: wicker
  - id: spool-1
    category: spool
    position: [-0.29, 0.55, 0.04]
    in: basket-1
    color: red
  - id: spool-2
    category: spool
    position: [-0.25, 0.55, 0.04]
    in: basket-1
    color: white
  - id: pincushion-1
    category: pincushion
    position: [-0.20, 0.56, 0.05]
    in: basket-1
    kind: tomato
  - id: jar-1
    category: jar
    position: [0.00, 0.55, 0.06]
    contents: buttons
  - id: tin-1
    category: biscuit tin
    position: [0.20, 0.55, 0.05]
    state: old
  - id: lid-1
    category: lid
    position: [0.20, 0.55, 0.105]
    rests_on: tin-1
  - id: box-1
    category: box
    position: [0.17, 0.55, 0.03]
    in: tin-1
    contents: pins
  - id: tape-1
    category: tape measure
    position: [0.24, 0.55, 0.03]
    in: tin-1
  - id: mug-1
    category: mug
    position: [-0.10, 0.15, 0.05]
  - id: pencil-1
    category: pencil
    position: [-0.11, 0.15, 0.10]
    in: mug-1
  - id: pencil-2
    category: pencil
    position: [-0.09, 0.15, 0.10]
    in: mug-1
  - id: pencil-3
    category: pencil
    position: [-0.10, 0.16, 0.10]
    in: mug-1
  - id: scissors-1
    category: scissors
    position: [0.45, 0.25, 0.01]
    kind: fabric
