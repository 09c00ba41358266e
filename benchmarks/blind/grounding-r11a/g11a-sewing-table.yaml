name: g11a-sewing-table
batch: "grounding-r11a"
description: >
  A sewing table with a Singer sewing machine at the back, a pincushion full
  of pins, a spool of red thread and a spool of white thread, a pair of
  fabric shears, a seam ripper, a tape measure, a thimble, a packet of
  needles, a tin of buttons, a piece of tailor's chalk, and a folded pair of
  jeans with a torn knee that needs patching.
requests:
  - text: "I sewed this seam crooked and need to undo it."
    kind: use
    targets: [seam-ripper-1]
  - text: "Do you see any thread that isn't red or white? I wanted navy."
    kind: negation
    targets: []
    why: The only thread is one red spool and one white spool.
  - text: "Ow, I keep jabbing my fingertip with the needle."
    kind: need
    targets: [thimble-1]
  - text: "The ones I've got to patch, bring them over here."
    kind: reference
    targets: [jeans-1]
  - text: "I lost a button off my coat. Got a spare one?"
    kind: category
    targets: [tin-1]
  - text: "Pass me something sharp and pointy."
    kind: property
    targets: [pincushion-1, needles-1, seam-ripper-1, shears-1]
    why: Pins, needles, the seam ripper and the shears are all sharp and pointed.
  - text: "The tape measure or the chalk, whichever's closer to you."
    kind: alternative
    targets: [tape-measure-1, chalk-1]
  - text: "Slide the Singer a bit closer to me."
    kind: brand
    targets: [machine-1]
objects:
  - id: machine-1
    category: sewing machine
    brand: "singer"
    position: [0.00, 0.60, 0.15]
  - id: pincushion-1
    category: pincushion
    contents: "pins"
    position: [-0.40, 0.30, 0.03]
  - id: spool-1
    category: spool of thread
    color: "red"
    position: [-0.30, 0.25, 0.03]
  - id: spool-2
    category: spool of thread
    color: "white"
    position: [-0.25, 0.25, 0.03]
  - id: shears-1
    category: fabric shears
    position: [0.30, 0.20, 0.01]
  - id: seam-ripper-1
    category: seam ripper
    position: [0.20, 0.15, 0.01]
  - id: tape-measure-1
    category: tape measure
    position: [0.40, 0.35, 0.01]
  - id: thimble-1
    category: thimble
    position: [-0.15, 0.20, 0.01]
  - id: needles-1
    category: needle packet
    position: [-0.10, 0.28, 0.00]
  - id: tin-1
    category: tin
    contents: "buttons"
    position: [-0.45, 0.50, 0.03]
  - id: chalk-1
    category: tailor's chalk
    position: [0.45, 0.20, 0.01]
  - id: jeans-1
    category: jeans
    state: "torn"
    position: [0.00, 0.30, 0.03]
