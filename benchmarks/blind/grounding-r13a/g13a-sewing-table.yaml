name: g13a-sewing-table
batch: "grounding-r13a"
description: >
  A sewing table with a Singer sewing machine, a tomato pincushion stuck full
  of pins, a spool of red thread, a spool of white thread, a pair of Gingher
  fabric shears, a seam ripper, a soft tape measure, a piece of tailor's
  chalk, a metal thimble, a small case of needles, a jar of buttons, an iron
  and a piece of blue denim.
requests:
  - text: "Where have my Gingher shears gone?"
    kind: brand
    targets: [shears-1]
  - text: "I need some thread."
    kind: category
    targets: [spool-1, spool-2]
  - text: "Thread in any colour except red or white."
    kind: negation
    targets: []
    why: "the only spools are red and white"
  - text: "Argh, this seam came out completely crooked."
    kind: need
    targets: [ripper-1]
    why: "a seam ripper is how you undo a bad seam"
  - text: "I want to mark where the hem goes on this fabric."
    kind: use
    targets: [chalk-1]
  - text: "Gather up anything sharp so it's out of the toddler's reach."
    kind: property
    targets: [shears-1, ripper-1, cushion-1, case-1]
    why: "the pins and needles are sharp too"
  - text: "The fabric I was cutting a minute ago — pass it back."
    kind: reference
    targets: [fabric-1]
  - text: "Pins or a clip, something to hold this hem in place."
    kind: alternative
    targets: [cushion-1]
objects:
  - id: machine-1
    category: sewing machine
    brand: singer
    position: [0.0, 0.6, 0.15]
  - id: cushion-1
    category: pincushion
    contents: pins
    position: [-0.4, 0.35, 0.03]
  - id: spool-1
    category: spool
    contents: thread
    color: red
    position: [-0.3, 0.25, 0.02]
  - id: spool-2
    category: spool
    contents: thread
    color: white
    position: [-0.25, 0.25, 0.02]
  - id: shears-1
    category: scissors
    kind: fabric shears
    brand: gingher
    position: [0.3, 0.2, 0.01]
  - id: ripper-1
    category: seam ripper
    position: [0.2, 0.15, 0.01]
  - id: tape-1
    category: tape measure
    kind: soft
    position: [-0.1, 0.2, 0.01]
  - id: chalk-1
    category: tailor's chalk
    position: [0.05, 0.12, 0.01]
  - id: thimble-1
    category: thimble
    material: metal
    position: [-0.35, 0.15, 0.01]
  - id: case-1
    category: case
    contents: needles
    size: small
    position: [-0.2, 0.4, 0.01]
  - id: jar-1
    category: jar
    contents: buttons
    position: [-0.5, 0.55, 0.05]
  - id: iron-1
    category: iron
    position: [0.5, 0.55, 0.08]
  - id: fabric-1
    category: fabric
    color: blue
    material: denim
    position: [0.15, 0.35, 0.005]
