name: g10b-sewing-table
batch: "grounding-r10b"
description: >
  A sewing table with a Singer sewing machine, a pair of fabric scissors, a
  red tomato-shaped pincushion, spools of white, black and red thread, a
  yellow cloth measuring tape, a seam ripper, a metal thimble, a folded piece
  of blue denim, a biscuit tin full of buttons, a piece of tailor's chalk and a
  packet of hand-sewing needles.
requests:
  - text: "Something to unpick this crooked seam."
    kind: use
    targets: [ripper-1]
  - text: "Thread, but not the white or the black."
    kind: negation
    targets: [spool-3]
  - text: "Hand me some thread, any colour."
    kind: category
    targets: [spool-1, spool-2, spool-3]
  - text: "I want to stick this needle back in that red tomato thing — just pass it to me."
    kind: reference
    targets: [pincushion-1]
  - text: "Anything pointy?"
    kind: property
    targets: [needles-1, ripper-1, scissors-1]
    why: the needles, the seam ripper and the scissors all have points.
  - text: "Can I get the chalk or the measuring tape?"
    kind: alternative
    targets: [chalk-1, tape-1]
  - text: "I keep stabbing my fingertip with the needle."
    kind: need
    targets: [thimble-1]
  - text: "Slide the Singer over here a bit?"
    kind: brand
    targets: [machine-1]
objects:
  - id: machine-1
    category: sewing machine
    brand: singer
    position: [0.00, 0.55, 0.15]
  - id: scissors-1
    category: scissors
    kind: fabric
    position: [-0.40, 0.15, 0.01]
  - id: pincushion-1
    category: pincushion
    color: red
    shape: tomato
    position: [-0.25, 0.30, 0.03]
  - id: spool-1
    category: spool
    contents: thread
    color: white
    position: [0.20, 0.20, 0.02]
  - id: spool-2
    category: spool
    contents: thread
    color: black
    position: [0.24, 0.20, 0.02]
  - id: spool-3
    category: spool
    contents: thread
    color: red
    position: [0.28, 0.20, 0.02]
  - id: tape-1
    category: measuring tape
    material: cloth
    color: yellow
    position: [0.40, 0.10, 0.01]
  - id: ripper-1
    category: seam ripper
    position: [-0.10, 0.10, 0.005]
  - id: thimble-1
    category: thimble
    material: metal
    position: [0.05, 0.15, 0.01]
  - id: fabric-1
    category: fabric
    kind: denim
    color: blue
    state: folded
    position: [0.45, 0.40, 0.02]
  - id: tin-1
    category: tin
    contents: buttons
    position: [-0.45, 0.50, 0.05]
  - id: chalk-1
    category: tailor's chalk
    position: [0.10, 0.05, 0.005]
  - id: needles-1
    category: needles
    kind: packet
    position: [-0.20, 0.10, 0.003]
