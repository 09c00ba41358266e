name: g8b-sewing-table
batch: "grounding-r8b"
description: >
  A sewing table with a sewing machine, a red pincushion full of pins, spools
  of black, white and red thread, a pair of fabric shears, a soft tape
  measure, a metal thimble, a seam ripper, a piece of tailor's chalk, a Royal
  Dansk cookie tin full of buttons, a folded piece of blue floral fabric and a
  hot iron that is still plugged in.
requests:
  - text: "Grab the Royal Dansk tin, I need a button."
    kind: brand
    targets: [tin-1]
  - text: "Thread, any colour but white."
    kind: negation
    targets: [spool-1, spool-3]
  - text: "That iron's still plugged in, pass it here so I can switch it off."
    kind: reference
    targets: [iron-1]
  - text: "Careful, I want something with a sharp point."
    kind: property
    targets: [pincushion-1, ripper-1, shears-1]
    why: The pins, the seam ripper and the shears all have sharp points.
  - text: "What can I mark the cutting line on the fabric with?"
    kind: use
    targets: [chalk-1]
  - text: "A spool of thread, please."
    kind: category
    targets: [spool-1, spool-2, spool-3]
  - text: "Thread to match this blue fabric."
    kind: combined
    targets: []
    why: The thread is black, white and red; none is blue.
objects:
  - id: machine-1
    category: sewing machine
    position: [-0.30, 0.45, 0.15]
  - id: pincushion-1
    category: pincushion
    contents: pins
    color: red
    position: [0.00, 0.30, 0.03]
  - id: spool-1
    category: spool
    contents: thread
    color: black
    position: [0.10, 0.35, 0.02]
  - id: spool-2
    category: spool
    contents: thread
    color: white
    position: [0.14, 0.35, 0.02]
  - id: spool-3
    category: spool
    contents: thread
    color: red
    position: [0.18, 0.35, 0.02]
  - id: shears-1
    category: scissors
    kind: fabric shears
    position: [0.25, 0.10, 0.01]
  - id: tape-1
    category: tape measure
    kind: soft
    position: [-0.05, 0.10, 0.01]
  - id: thimble-1
    category: thimble
    material: metal
    position: [0.05, 0.18, 0.01]
  - id: ripper-1
    category: seam ripper
    position: [0.12, 0.12, 0.005]
  - id: chalk-1
    category: tailor's chalk
    position: [0.18, 0.08, 0.005]
  - id: tin-1
    category: tin
    brand: royal dansk
    contents: buttons
    position: [0.35, 0.40, 0.04]
  - id: fabric-1
    category: fabric
    color: blue
    pattern: floral
    position: [-0.20, 0.15, 0.02]
  - id: iron-1
    category: iron
    state: hot
    position: [0.50, 0.30, 0.07]
