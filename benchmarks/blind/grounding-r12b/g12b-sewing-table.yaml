name: g12b-sewing-table
batch: "grounding-r12b"
description: >
  A sewing table with a Singer sewing machine at the back. In front of it are a
  pincushion full of pins, a spool of red thread, a spool of white thread, a
  pack of needles, a pair of fabric shears, a seam ripper, a measuring tape, a
  thimble, a tin of buttons, a piece of tailor's chalk and a folded piece of
  blue denim.
requests:
  - text: this seam came out crooked, I need to undo it
    kind: use
    targets: [ripper-1]
  - text: I keep jabbing my fingertip pushing the needle through
    kind: need
    targets: [thimble-1]
  - text: hand me anything with a sharp point or edge
    kind: property
    targets: [shears-1, ripper-1, pack-1, pincushion-1]
    why: shears, seam ripper, needles and pins are all sharp
  - text: red or white thread, whichever you grab first
    kind: alternative
    targets: [spool-1, spool-2]
  - text: I need to press this hem flat before I stitch it
    kind: need
    targets: []
    why: there is no iron on the table
  - text: thread, but not the red
    kind: negation
    targets: [spool-2]
  - text: something blue I can cut a patch out of
    kind: combined
    targets: [fabric-1]
  - text: I lost a button off my coat, can I have one?
    kind: category
    targets: [tin-1]
    why: the buttons are in the tin
objects:
  - {id: machine-1, category: sewing machine, brand: singer, position: [0.00, 0.50, 0.15]}
  - {id: pincushion-1, category: pincushion, contents: pins, position: [-0.50, 0.20, 0.03]}
  - {id: spool-1, category: spool, contents: thread, color: red, position: [-0.38, 0.22, 0.02]}
  - {id: spool-2, category: spool, contents: thread, color: white, position: [-0.32, 0.22, 0.02]}
  - {id: pack-1, category: needles, position: [-0.22, 0.15, 0.00]}
  - {id: shears-1, category: fabric shears, position: [-0.10, 0.15, 0.01]}
  - {id: ripper-1, category: seam ripper, position: [0.02, 0.14, 0.01]}
  - {id: tape-1, category: measuring tape, position: [0.14, 0.18, 0.01]}
  - {id: thimble-1, category: thimble, position: [0.24, 0.15, 0.01]}
  - {id: tin-1, category: tin, contents: buttons, position: [0.34, 0.22, 0.02]}
  - {id: chalk-1, category: chalk, type: tailor's chalk, position: [0.44, 0.14, 0.00]}
  - {id: fabric-1, category: fabric, material: denim, color: blue, state: folded, position: [0.50, 0.30, 0.02]}
