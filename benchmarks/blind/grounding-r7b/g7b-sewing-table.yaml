name: g7b-sewing-table
batch: "grounding-r7b"
description: >
  A sewing table. A Singer sewing machine sits at the back. In front of it are a
  pair of fabric shears, a red tomato pincushion full of pins, a spool of white
  thread, a spool of black thread, a soft measuring tape, a metal thimble, a
  seam ripper, a piece of tailor's chalk, a folded piece of blue denim, a tin of
  buttons and a hot iron standing on its heel.
requests:
  - text: "Something to undo this crooked seam."
    kind: use
    targets: [ripper-1]
    why: "A seam ripper is the tool for unpicking stitches."
  - text: "Scoot the Singer over to me."
    kind: brand
    targets: [machine-1]
  - text: "Which thing's hot? Hand it over carefully, by the handle."
    kind: property
    targets: [iron-1]
  - text: "I need some thread."
    kind: category
    targets: [spool-1, spool-2]
  - text: "Thread, but not the white."
    kind: negation
    targets: [spool-2]
  - text: "The needle keeps jabbing my fingertip."
    kind: need
    targets: [thimble-1]
  - text: "That tin, I need a button from it."
    kind: reference
    targets: [tin-1]
  - text: "The blue silk, please."
    kind: combined
    targets: []
    why: "The only blue fabric is denim; there is no silk."
objects:
  - id: machine-1
    category: sewing machine
    brand: singer
    position: [0.00, 0.55, 0.15]
  - id: shears-1
    category: shears
    type: fabric
    position: [-0.45, 0.20, 0.01]
  - id: pincushion-1
    category: pincushion
    color: red
    contents: pins
    position: [-0.35, 0.30, 0.03]
  - id: spool-1
    category: spool
    contents: thread
    color: white
    position: [-0.25, 0.20, 0.02]
  - id: spool-2
    category: spool
    contents: thread
    color: black
    position: [-0.20, 0.22, 0.02]
  - id: tape-1
    category: measuring tape
    position: [-0.10, 0.15, 0.01]
  - id: thimble-1
    category: thimble
    material: metal
    position: [0.00, 0.15, 0.01]
  - id: ripper-1
    category: seam ripper
    position: [0.08, 0.18, 0.005]
  - id: chalk-1
    category: tailor's chalk
    position: [0.15, 0.15, 0.005]
  - id: fabric-1
    category: fabric
    material: denim
    color: blue
    state: folded
    position: [0.25, 0.30, 0.02]
  - id: tin-1
    category: tin
    contents: buttons
    position: [0.38, 0.20, 0.03]
  - id: iron-1
    category: iron
    state: hot
    position: [0.50, 0.35, 0.08]
