name: g14a-sewing-table
batch: "grounding-r14a"
description: >
  A sewing table with a Singer sewing machine, a red pincushion full of pins, a
  spool of white thread and a spool of black thread, a pair of Gingher fabric
  shears, a seam ripper and a yellow measuring tape. There is tailor's chalk, a
  metal thimble, a packet of needles, a piece of blue denim, a tin of buttons
  and a hot iron.
requests:
  - text: "I need to undo these stitches."
    kind: use
    targets: [ripper-1]
  - text: "Where are the Gingher shears?"
    kind: brand
    targets: [scissors-1]
  - text: "Careful, anything pointy out?"
    kind: property
    targets: [pincushion-1, pack-1, ripper-1, scissors-1]
    why: pins, needles, the seam ripper and the shears all have points
  - text: "I keep pricking my finger on the needle."
    kind: need
    targets: [thimble-1]
  - text: "Thread, anything but white"
    kind: negation
    targets: [thread-2]
  - text: "Bring me that tin, I want to see what's in it."
    kind: reference
    targets: [tin-1]
  - text: "A zipper or some Velcro for this bag"
    kind: alternative
    targets: []
    why: there are buttons but no zipper or Velcro
  - text: "Something to mark the denim that'll wash out"
    kind: combined
    targets: [chalk-1]
objects:
  - id: machine-1
    category: sewing machine
    brand: singer
    position: [-0.30, 0.50, 0.15]
  - id: pincushion-1
    category: pincushion
    color: red
    contents: pins
    position: [0.05, 0.40, 0.03]
  - id: thread-1
    category: thread
    color: white
    position: [0.12, 0.35, 0.03]
  - id: thread-2
    category: thread
    color: black
    position: [0.17, 0.35, 0.03]
  - id: scissors-1
    category: scissors
    brand: gingher
    kind: fabric
    position: [0.25, 0.15, 0.01]
  - id: ripper-1
    category: seam ripper
    position: [0.18, 0.10, 0.01]
  - id: tape-1
    category: measuring tape
    color: yellow
    position: [-0.05, 0.10, 0.01]
  - id: chalk-1
    category: chalk
    kind: tailor's
    position: [0.30, 0.25, 0.01]
  - id: thimble-1
    category: thimble
    material: metal
    position: [0.35, 0.30, 0.01]
  - id: pack-1
    category: packet
    contents: needles
    position: [0.40, 0.20, 0.00]
  - id: fabric-1
    category: fabric
    color: blue
    material: denim
    position: [-0.20, 0.20, 0.00]
  - id: tin-1
    category: tin
    contents: buttons
    position: [0.45, 0.40, 0.03]
  - id: iron-1
    category: iron
    state: hot
    position: [-0.45, 0.20, 0.07]
