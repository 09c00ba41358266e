name: r13b-containers-craft
batch: "reading-r13b"
style: "containers"
description: >
  My sewing things are out on the craft table. There's a wicker basket, and in the
  basket is an old biscuit tin with its lid on, and inside the tin are three
  spools of thread: red, white and black. Next to the basket is a glass jar of
  buttons and a tomato-shaped pincushion. There's a little cardboard box with a
  thimble in it, and a cup with four pencils standing in it for marking fabric.
requests:
  - text: the red thread
    targets: [spool-1]
  - text: a spool of thread
    targets: [spool-1, spool-2, spool-3]
  - text: the thimble
    targets: [thimble-1]
  - text: the buttons
    targets: [jar-1]
  - text: a pencil
    targets: [pencil-1, pencil-2, pencil-3, pencil-4]
  - text: the biscuit tin
    targets: [tin-1]
  - text: the pincushion
    targets: [pin-1]
objects:
  - id: basket-1
    category: basket
    position: [-0.30, 0.40, 0.08]
    material: wicker
  - id: tin-1
    category: tin
    position: [-0.30, 0.40, 0.07]
    in: basket-1
    kind: biscuit
    state: old
  - id: lid-1
    category: lid
    position: [-0.30, 0.40, 0.11]
    rests_on: tin-1
  - id: spool-1
    category: spool
    position: [-0.33, 0.40, 0.08]
    in: tin-1
    color: red
  - id: spool-2
    category: spool
    position: [-0.30, 0.40, 0.08]
    in: tin-1
    color: white
  - id: spool-3
    category: spool
    position: [-0.27, 0.40, 0.08]
    in: tin-1
    color: black
  - id: jar-1
    category: jar
    position: [-0.05, 0.45, 0.06]
    material: glass
    contents: buttons
  - id: pin-1
    category: pincushion
    position: [0.05, 0.35, 0.03]
    shape: tomato
  - id: box-1
    category: box
    position: [0.25, 0.25, 0.02]
    material: cardboard
  - id: thimble-1
    category: thimble
    position: [0.25, 0.25, 0.02]
    in: box-1
  - id: cup-1
    category: cup
    position: [0.45, 0.45, 0.05]
  - id: pencil-1
    category: pencil
    position: [0.44, 0.44, 0.10]
    in: cup-1
  - id: pencil-2
    category: pencil
    position: [0.46, 0.44, 0.10]
    in: cup-1
  - id: pencil-3
    category: pencil
    position: [0.44, 0.46, 0.10]
    in: cup-1
  - id: pencil-4
    category: pencil
    position: [0.46, 0.46, 0.10]
    in: cup-1
