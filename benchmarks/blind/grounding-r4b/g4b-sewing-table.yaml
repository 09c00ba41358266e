name: g4b-sewing-table
batch: "grounding-r4b"
description: >
  A sewing table. There is a Singer sewing machine, a pair of fabric scissors,
  a tiny pair of embroidery scissors, a red tomato-shaped pincushion, spools of
  white, black and red thread, a measuring tape, a metal thimble, a seam
  ripper, a piece of blue denim, a piece of tailor's chalk, a Royal Dansk
  cookie tin full of buttons, and a mug of hot tea.
requests:
  - text: "Hand me a spool of thread."
    kind: category
    targets: [spool-1, spool-2, spool-3]
  - text: "Thread that's neither black nor white."
    kind: negation
    targets: [spool-3]
  - text: "Something to unpick this wonky seam."
    kind: use
    targets: [ripper-1, scissors-2]
    why: "The seam ripper is made for it; tiny embroidery scissors can snip the stitches."
  - text: "I keep stabbing my fingertip with the needle."
    kind: need
    targets: [thimble-1]
  - text: "The thing I stuck all my pins into, where's it gone?"
    kind: reference
    targets: [pincushion-1]
  - text: "Anything red?"
    kind: property
    targets: [pincushion-1, spool-3]
  - text: "Scissors for cutting cloth, not the tiny ones."
    kind: combined
    targets: [scissors-1]
  - text: "Pass me the Royal Dansk tin, I need a button."
    kind: brand
    targets: [tin-1]
objects:
  - id: machine-1
    category: sewing machine
    brand: singer
    position: [0.00, 0.50, 0.15]
  - id: scissors-1
    category: scissors
    kind: fabric
    position: [-0.35, 0.15, 0.01]
  - id: scissors-2
    category: scissors
    kind: embroidery
    size: tiny
    position: [-0.25, 0.10, 0.01]
  - id: pincushion-1
    category: pincushion
    color: red
    shape: tomato
    position: [0.30, 0.20, 0.03]
  - id: spool-1
    category: spool
    contents: thread
    color: white
    position: [0.40, 0.35, 0.02]
  - id: spool-2
    category: spool
    contents: thread
    color: black
    position: [0.45, 0.37, 0.02]
  - id: spool-3
    category: spool
    contents: thread
    color: red
    position: [0.50, 0.39, 0.02]
  - id: tape-1
    category: measuring tape
    position: [-0.10, 0.12, 0.01]
  - id: thimble-1
    category: thimble
    material: metal
    position: [0.15, 0.10, 0.01]
  - id: ripper-1
    category: seam ripper
    position: [0.05, 0.08, 0.01]
  - id: fabric-1
    category: fabric
    kind: denim
    color: blue
    position: [-0.20, 0.30, 0.01]
  - id: chalk-1
    category: tailor's chalk
    position: [-0.05, 0.25, 0.01]
  - id: tin-1
    category: tin
    contents: buttons
    brand: royal dansk
    position: [-0.45, 0.45, 0.04]
  - id: mug-1
    category: mug
    contents: tea
    state: hot
    position: [0.50, 0.60, 0.05]
