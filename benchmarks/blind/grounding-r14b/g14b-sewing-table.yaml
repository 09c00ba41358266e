name: g14b-sewing-table
batch: "grounding-r14b"
description: >
  A sewing table with a pincushion full of pins, a spool of red thread, a spool
  of white thread, a pair of Fiskars fabric scissors, a seam ripper, a soft tape
  measure, a thimble, a packet of needles, a piece of blue tailor's chalk, a
  folded piece of denim, and a mug of coffee.
requests:
  - text: "I need something to undo this crooked stitch."
    kind: use
    targets: [seam-ripper-1]
  - text: "I keep pricking my finger on the needle."
    kind: need
    targets: [thimble-1]
  - text: "Hand me the Fiskars."
    kind: brand
    targets: [scissors-1]
  - text: "Thread, but not the red."
    kind: negation
    targets: [spool-2]
  - text: "Pass me anything sharp so I can put it away before the kids come in."
    kind: property
    targets: [scissors-1, seam-ripper-1, packet-1, pincushion-1]
    why: "Scissors, the seam ripper, the needles and the pins are all sharp."
  - text: "That denim I folded up earlier, pass it over."
    kind: reference
    targets: [fabric-1]
  - text: "The chalk or a pin, I need to mark where the hem goes."
    kind: alternative
    targets: [chalk-1, pincushion-1]
  - text: "Do you see any green thread?"
    kind: combined
    targets: []
    why: "The thread is red or white."
objects:
  - id: pincushion-1
    category: pincushion
    contents: pins
    position: [-0.45, 0.35, 0.03]
  - id: spool-1
    category: spool
    contents: thread
    color: red
    position: [-0.32, 0.40, 0.03]
  - id: spool-2
    category: spool
    contents: thread
    color: white
    position: [-0.25, 0.40, 0.03]
  - id: scissors-1
    category: scissors
    brand: fiskars
    kind: fabric scissors
    position: [-0.10, 0.20, 0.01]
  - id: seam-ripper-1
    category: seam ripper
    position: [0.02, 0.18, 0.01]
  - id: tape-measure-1
    category: tape measure
    kind: soft
    position: [0.12, 0.30, 0.01]
  - id: thimble-1
    category: thimble
    position: [0.20, 0.22, 0.01]
  - id: packet-1
    category: packet
    contents: needles
    position: [0.28, 0.25, 0.01]
  - id: chalk-1
    category: chalk
    kind: tailor's chalk
    color: blue
    position: [0.35, 0.20, 0.01]
  - id: fabric-1
    category: fabric
    material: denim
    state: folded
    position: [0.10, 0.50, 0.03]
  - id: mug-1
    category: mug
    contents: coffee
    position: [0.48, 0.45, 0.05]
