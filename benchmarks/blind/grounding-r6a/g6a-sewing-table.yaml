name: g6a-sewing-table
batch: "grounding-r6a"
description: >
  A sewing table with a Singer sewing machine, a red tomato pincushion stuck
  full of pins, a pair of fabric shears, small thread snips, a spool of white
  thread and a spool of navy thread, a soft measuring tape, a seam ripper, a
  piece of tailor's chalk, a blue Royal Dansk cookie tin that's full of
  buttons, a thimble and a folded piece of floral cotton fabric.
requests:
  - text: I messed up this seam and need to unpick the stitches.
    kind: need
    targets: [ripper-1]
    why: The seam ripper is the tool made for unpicking stitches.
  - text: Is there any thread?
    kind: category
    targets: [spool-1, spool-2]
  - text: Thread, but not the white.
    kind: negation
    targets: [spool-2]
  - text: Are there any Royal Dansk cookies left? I'm starving.
    kind: brand
    targets: []
    why: The Royal Dansk tin holds buttons, not cookies.
  - text: I want to mark the cutting line on this fabric first.
    kind: use
    targets: [chalk-1]
  - text: Anything pointy?
    kind: property
    targets: [pincushion-1, ripper-1, snips-1, scissors-1]
    why: The pins, the seam ripper, the snips and the shears all have points.
  - text: The measuring tape or the chalk.
    kind: alternative
    targets: [tape-1, chalk-1]
  - text: That tin with the buttons in it, bring it here.
    kind: reference
    targets: [tin-1]
objects:
  - id: machine-1
    category: sewing machine
    brand: singer
    position: [-0.3, 0.5, 0.15]
  - id: pincushion-1
    category: pincushion
    color: red
    contents: pins
    position: [0.1, 0.45, 0.03]
  - id: scissors-1
    category: scissors
    kind: fabric shears
    position: [0.2, 0.2, 0.01]
  - id: snips-1
    category: thread snips
    position: [0.3, 0.25, 0.01]
  - id: spool-1
    category: spool of thread
    color: white
    position: [0.0, 0.3, 0.025]
  - id: spool-2
    category: spool of thread
    color: navy
    position: [0.05, 0.32, 0.025]
  - id: tape-1
    category: measuring tape
    kind: soft
    position: [-0.1, 0.15, 0.01]
  - id: ripper-1
    category: seam ripper
    position: [0.38, 0.2, 0.005]
  - id: chalk-1
    category: tailor's chalk
    position: [0.42, 0.3, 0.005]
  - id: tin-1
    category: tin
    brand: royal dansk
    contents: buttons
    color: blue
    position: [0.5, 0.5, 0.05]
  - id: thimble-1
    category: thimble
    position: [0.25, 0.4, 0.01]
  - id: fabric-1
    category: fabric
    pattern: floral
    material: cotton
    state: folded
    position: [-0.15, 0.3, 0.02]
