name: g5a-sewing-table
batch: "grounding-r5a"
description: >
  The sewing table has a Singer sewing machine, a red tomato pincushion full
  of pins, a pair of fabric scissors, a seam ripper, three spools of thread
  (black, white and navy blue), a yellow measuring tape, a tin of buttons, a
  metal thimble, and a piece of white tailor's chalk.
requests:
  - text: "I need some thread."
    kind: category
    targets: [spool-1, spool-2, spool-3]
  - text: "Something to unpick this wonky seam."
    kind: use
    targets: [ripper-1]
  - text: "Ow, that's the third time I've stabbed my finger."
    kind: need
    targets: [thimble-1]
  - text: "Chalk or a pin, I just need to mark the hem."
    kind: alternative
    targets: [chalk-1, pincushion-1]
    why: The pins are stuck in the pincushion, so handing over the pincushion gives the pins.
  - text: "Pass the red thing."
    kind: property
    targets: [pincushion-1]
  - text: "That tin, the one that rattles, slide it over."
    kind: reference
    targets: [tin-1]
  - text: "Any scissors I can use on paper, not the fabric ones?"
    kind: negation
    targets: []
    why: The only scissors are the fabric scissors.
  - text: "Something soft and bendy to measure round my waist."
    kind: combined
    targets: [tape-1]
objects:
  - id: machine-1
    category: sewing machine
    brand: singer
    position: [-0.30, 0.50, 0.15]
  - id: pincushion-1
    category: pincushion
    color: red
    shape: tomato
    contents: pins
    position: [0.10, 0.40, 0.03]
  - id: scissors-1
    category: scissors
    kind: fabric scissors
    position: [0.20, 0.15, 0.01]
  - id: ripper-1
    category: seam ripper
    position: [0.05, 0.12, 0.01]
  - id: spool-1
    category: spool
    contents: thread
    color: black
    position: [0.25, 0.45, 0.03]
  - id: spool-2
    category: spool
    contents: thread
    color: white
    position: [0.30, 0.45, 0.03]
  - id: spool-3
    category: spool
    contents: thread
    color: navy blue
    position: [0.35, 0.45, 0.03]
  - id: tape-1
    category: measuring tape
    color: yellow
    position: [0.40, 0.25, 0.02]
  - id: tin-1
    category: tin
    contents: buttons
    position: [0.45, 0.55, 0.03]
  - id: thimble-1
    category: thimble
    material: metal
    position: [0.15, 0.25, 0.01]
  - id: chalk-1
    category: tailor's chalk
    color: white
    position: [-0.05, 0.20, 0.005]
