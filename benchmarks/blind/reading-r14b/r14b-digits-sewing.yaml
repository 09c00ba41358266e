name: r14b-digits-sewing
batch: "reading-r14b"
style: "digits"
description: >-
  Sewing table. 1 sewing machine at the back. 3 spools of thread to the right of
  it, 2 red and 1 black. A pair of scissors, a pincushion full of pins, a couple
  of measuring tapes, 1 box of buttons. 4 squares of fabric in a stack at the
  front, the top 1 is floral and the other 3 are plain.
requests:
  - text: a red spool
    targets: [spool-1, spool-2]
  - text: the black thread
    targets: [spool-3]
  - text: the floral fabric
    targets: [fabric-4]
  - text: the bottom square of fabric
    targets: [fabric-1]
  - text: a measuring tape
    targets: [tape-1, tape-2]
  - text: the buttons
    targets: [box-1]
  - text: a plain fabric square
    targets: [fabric-1, fabric-2, fabric-3]
objects:
  - id: machine-1
    category: sewing machine
    position: [-0.10, 0.65, 0.15]
  - id: spool-1
    category: spool
    position: [0.25, 0.65, 0.03]
    color: red
  - id: spool-2
    category: spool
    position: [0.30, 0.65, 0.03]
    color: red
  - id: spool-3
    category: spool
    position: [0.35, 0.65, 0.03]
    color: black
  - id: scissors-1
    category: scissors
    position: [0.35, 0.30, 0.01]
  - id: pincushion-1
    category: pincushion
    position: [0.45, 0.45, 0.03]
    contents: pins
  - id: tape-1
    category: measuring tape
    position: [-0.40, 0.30, 0.01]
  - id: tape-2
    category: measuring tape
    position: [-0.45, 0.20, 0.01]
  - id: box-1
    category: box
    position: [-0.40, 0.50, 0.03]
    contents: buttons
  - id: fabric-1
    category: fabric square
    position: [0.00, 0.20, 0.001]
    pattern: plain
  - id: fabric-2
    category: fabric square
    position: [0.00, 0.20, 0.003]
    rests_on: fabric-1
    pattern: plain
  - id: fabric-3
    category: fabric square
    position: [0.00, 0.20, 0.005]
    rests_on: fabric-2
    pattern: plain
  - id: fabric-4
    category: fabric square
    position: [0.00, 0.20, 0.007]
    rests_on: fabric-3
    pattern: floral
