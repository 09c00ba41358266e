name: g7a-sewing-table
batch: "grounding-r7a"
description: >
  A sewing table. There is a red tomato pincushion, a spool of black thread, a
  spool of white thread, a spool of red thread, a pair of Gingher fabric
  shears, a seam ripper, a measuring tape, a small tin of pins, a metal
  thimble, a piece of tailor's chalk, a folded piece of blue denim, a jar of
  buttons and an iron that is switched on and hot.
requests:
  - kind: category
    text: I need some thread
    targets: [spool-1, spool-2, spool-3]
  - kind: brand
    text: hand me the Ginghers
    targets: [shears-1]
  - kind: negation
    text: thread, though not black and not white
    targets: [spool-3]
  - kind: use
    text: I want to mark where to cut on this fabric
    targets: [chalk-1]
  - kind: need
    text: I sewed this seam crooked and have to undo it
    targets: [ripper-1]
  - kind: property
    text: careful, is anything here hot?
    targets: [iron-1]
  - kind: reference
    text: that jar, the one with all the buttons
    targets: [jar-1]
  - kind: combined
    text: something small and metal to protect my fingertip
    targets: [thimble-1]
objects:
  - id: pincushion-1
    category: pincushion
    color: red
    kind: tomato
    position: [-0.45, 0.35, 0.03]
  - id: spool-1
    category: spool of thread
    color: black
    position: [-0.30, 0.45, 0.02]
  - id: spool-2
    category: spool of thread
    color: white
    position: [-0.25, 0.45, 0.02]
  - id: spool-3
    category: spool of thread
    color: red
    position: [-0.20, 0.45, 0.02]
  - id: shears-1
    category: scissors
    brand: gingher
    kind: fabric shears
    position: [0.00, 0.15, 0.01]
  - id: ripper-1
    category: seam ripper
    position: [0.10, 0.20, 0.01]
  - id: tape-1
    category: measuring tape
    position: [0.20, 0.30, 0.01]
  - id: tin-1
    category: tin
    contents: pins
    position: [-0.10, 0.30, 0.02]
  - id: thimble-1
    category: thimble
    material: metal
    position: [-0.05, 0.20, 0.01]
  - id: chalk-1
    category: tailor's chalk
    position: [0.15, 0.10, 0.01]
  - id: fabric-1
    category: fabric
    material: denim
    color: blue
    state: folded
    position: [0.00, 0.45, 0.02]
  - id: jar-1
    category: jar
    contents: buttons
    position: [0.35, 0.50, 0.05]
  - id: iron-1
    category: iron
    state: hot
    position: [0.50, 0.40, 0.08]
