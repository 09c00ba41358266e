name: g4a-sewing-table
batch: "grounding-r4a"
description: >
  A sewing table with a pincushion full of pins, a spool of white thread, a
  spool of black thread, a seam ripper, a pair of Gingher fabric shears, a
  tape measure, a thimble, a box of needles, a piece of tailor's chalk and a
  jar of buttons.
requests:
  - text: these stitches came out wonky, I need to undo them
    kind: use
    targets: [ripper-1]
  - text: thread that isn't white
    kind: negation
    targets: [spool-2]
  - text: I keep stabbing my finger pushing the needle through this denim
    kind: need
    targets: [thimble-1]
  - text: anything with a sharp point, careful
    kind: property
    targets: [pincushion-1, ripper-1, shears-1, box-1]
    why: the pins, the seam ripper, the shears and the needles are all pointed
  - text: chalk or a pin, I want to mark where the hem goes
    kind: alternative
    targets: [chalk-1, pincushion-1]
  - text: pass me some thread
    kind: category
    targets: [spool-1, spool-2]
  - text: something to cut the fabric with, not the little seam ripper
    kind: combined
    targets: [shears-1]
  - text: hand me the Ginghers
    kind: brand
    targets: [shears-1]
objects:
  - id: pincushion-1
    category: pincushion
    contents: pins
    position: [-0.35, 0.30, 0.03]
  - id: spool-1
    category: spool
    contents: thread
    color: white
    position: [-0.20, 0.35, 0.03]
  - id: spool-2
    category: spool
    contents: thread
    color: black
    position: [-0.14, 0.35, 0.03]
  - id: ripper-1
    category: seam ripper
    position: [-0.05, 0.12, 0.01]
  - id: shears-1
    category: fabric shears
    brand: gingher
    position: [0.15, 0.15, 0.01]
  - id: tape-1
    category: tape measure
    position: [0.30, 0.25, 0.01]
  - id: thimble-1
    category: thimble
    position: [0.05, 0.25, 0.01]
  - id: box-1
    category: box
    contents: needles
    position: [0.20, 0.38, 0.01]
  - id: chalk-1
    category: tailor's chalk
    position: [0.38, 0.10, 0.01]
  - id: jar-1
    category: jar
    contents: buttons
    position: [0.40, 0.40, 0.05]
