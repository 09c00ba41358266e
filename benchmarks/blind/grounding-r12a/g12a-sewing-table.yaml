name: g12a-sewing-table
batch: "grounding-r12a"
description: >
  A sewing table: a Singer sewing machine, a red tomato pincushion full of
  pins, a spool of red thread, a spool of navy thread, a pair of Gingher fabric
  shears, a soft measuring tape, a folded piece of denim, a packet of
  hand-sewing needles, a seam ripper, a sliver of tailor's chalk, a metal
  thimble, a jar of buttons and a cup of chamomile tea.
requests:
  - text: "I need some thread"
    kind: category
    targets: [thread-1, thread-2]
  - text: "the Ginghers please, mind the blades"
    kind: brand
    targets: [shears-1]
  - text: "something pointy"
    kind: property
    targets: [pincushion-1, needles-1, ripper-1, shears-1]
    why: Pins, needles, the seam ripper and the shear blades are all pointed.
  - text: "I sewed this seam crooked and have to undo it"
    kind: need
    targets: [ripper-1]
  - text: "thread, just not the red"
    kind: negation
    targets: [thread-2]
  - text: "something to mark where I'm going to cut the fabric"
    kind: use
    targets: [chalk-1]
  - text: "needles or pins, I just need to hold this hem in place"
    kind: alternative
    targets: [needles-1, pincushion-1]
    why: The pins are in the pincushion.
  - text: "something to press this seam flat"
    kind: use
    targets: []
    why: There is no iron on the table.
objects:
  - id: machine-1
    category: sewing machine
    brand: singer
    position: [0.00, 0.50, 0.15]
  - id: pincushion-1
    category: pincushion
    contents: pins
    color: red
    position: [-0.40, 0.25, 0.03]
  - id: thread-1
    category: thread
    color: red
    position: [-0.30, 0.15, 0.02]
  - id: thread-2
    category: thread
    color: navy
    position: [-0.25, 0.15, 0.02]
  - id: shears-1
    category: scissors
    brand: gingher
    kind: fabric shears
    position: [0.30, 0.15, 0.01]
  - id: tape-1
    category: measuring tape
    position: [0.40, 0.25, 0.01]
  - id: fabric-1
    category: fabric
    kind: denim
    position: [0.10, 0.20, 0.02]
  - id: needles-1
    category: needles
    position: [-0.15, 0.10, 0.005]
  - id: ripper-1
    category: seam ripper
    position: [-0.10, 0.12, 0.005]
  - id: chalk-1
    category: tailor's chalk
    position: [0.20, 0.08, 0.005]
  - id: thimble-1
    category: thimble
    material: metal
    position: [-0.20, 0.30, 0.01]
  - id: buttons-1
    category: jar
    contents: buttons
    position: [-0.50, 0.45, 0.05]
  - id: tea-1
    category: cup
    contents: chamomile tea
    position: [0.50, 0.45, 0.04]
