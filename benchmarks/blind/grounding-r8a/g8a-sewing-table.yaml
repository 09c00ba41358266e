name: g8a-sewing-table
batch: "grounding-r8a"
description: >
  A sewing table with a pincushion stuck full of pins, a spool of red Gütermann
  thread, a spool of white thread, a pack of needles, a metal thimble, a pair
  of Gingher fabric shears, a seam ripper, a measuring tape, a piece of
  tailor's chalk, a tin of buttons, and a cup of chamomile tea.
requests:
  - text: I need to unpick this seam. What should I use?
    kind: use
    targets: [ripper-1]
  - text: anything pointy
    kind: property
    targets: [pins-1, pack-1, ripper-1, shears-1]
    why: pins, needles, the seam ripper's tip and the points of the shears all count
  - text: I keep pricking my finger on the needle.
    kind: need
    targets: [thimble-1]
  - text: Thread, not the red.
    kind: negation
    targets: [spool-2]
  - text: Hand me the Ginghers.
    kind: brand
    targets: [shears-1]
  - text: That tin with the buttons, bring it here.
    kind: reference
    targets: [tin-1]
  - text: Is there something to drink here?
    kind: category
    targets: [cup-1]
  - text: Something to mark the fabric with that isn't a pin.
    kind: combined
    targets: [chalk-1]
objects:
  - {id: pincushion-1, category: pincushion, position: [-0.40, 0.35, 0.03]}
  - {id: pins-1, category: pin, in: pincushion-1, position: [-0.40, 0.35, 0.05]}
  - {id: spool-1, category: spool, contents: thread, color: red, brand: gütermann, position: [-0.25, 0.40, 0.03]}
  - {id: spool-2, category: spool, contents: thread, color: white, position: [-0.18, 0.42, 0.03]}
  - {id: pack-1, category: pack, contents: needles, position: [-0.10, 0.20, 0.01]}
  - {id: thimble-1, category: thimble, material: metal, position: [0.00, 0.22, 0.01]}
  - {id: shears-1, category: fabric shears, brand: gingher, position: [0.15, 0.15, 0.01]}
  - {id: ripper-1, category: seam ripper, position: [0.25, 0.20, 0.01]}
  - {id: tape-1, category: measuring tape, position: [0.30, 0.35, 0.01]}
  - {id: chalk-1, category: tailor's chalk, position: [0.38, 0.25, 0.01]}
  - {id: tin-1, category: tin, contents: buttons, position: [0.45, 0.45, 0.03]}
  - {id: cup-1, category: cup, contents: chamomile tea, position: [0.55, 0.30, 0.05]}
