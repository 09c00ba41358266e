name: g5b-sewing-table
batch: "grounding-r5b"
description: >
  A sewing table with a Singer sewing machine, a red tomato-shaped
  pincushion full of pins, a pair of fabric shears, a small pair of thread
  snips, three spools of thread (white, black and navy), a tape measure, a
  seam ripper, a thimble, a tin of buttons, a piece of tailor's chalk, and a
  mug of chamomile tea.
requests:
  - text: "Hand me some thread."
    kind: category
    targets: [spool-1, spool-2, spool-3]
  - text: "Careful, which of these are pointy?"
    kind: property
    targets: [pincushion-1, ripper-1, shears-1, snips-1]
    why: "The pins, the seam ripper and the tips of both pairs of scissors are pointed."
  - text: "Ugh, I sewed this seam crooked, I'll have to undo the whole thing."
    kind: need
    targets: [ripper-1, snips-1]
    why: "A seam ripper is made for it; small snips also cut the stitches out."
  - text: "Thread, any colour except white."
    kind: negation
    targets: [spool-2, spool-3]
  - text: "Something to mark where I'm going to cut the fabric."
    kind: use
    targets: [chalk-1]
  - text: "My tea's gone cold. Pass that back anyway."
    kind: reference
    targets: [mug-1]
  - text: "A dark thread that isn't black."
    kind: combined
    targets: [spool-3]
  - text: "Is there thread in some other colour? Not the white, black or navy."
    kind: negation
    targets: []
    why: "Those three are the only spools."
objects:
  - id: machine-1
    category: sewing machine
    brand: singer
    position: [0.00, 0.55, 0.15]
  - id: pincushion-1
    category: pincushion
    contents: pins
    color: red
    shape: tomato
    position: [-0.30, 0.30, 0.03]
  - id: shears-1
    category: shears
    kind: fabric
    position: [0.30, 0.20, 0.01]
  - id: snips-1
    category: thread snips
    size: small
    position: [0.20, 0.15, 0.01]
  - id: spool-1
    category: spool
    contents: thread
    color: white
    position: [-0.15, 0.20, 0.02]
  - id: spool-2
    category: spool
    contents: thread
    color: black
    position: [-0.10, 0.22, 0.02]
  - id: spool-3
    category: spool
    contents: thread
    color: navy
    position: [-0.05, 0.20, 0.02]
  - id: tape-1
    category: tape measure
    position: [0.40, 0.40, 0.01]
  - id: ripper-1
    category: seam ripper
    position: [0.10, 0.20, 0.005]
  - id: thimble-1
    category: thimble
    position: [-0.40, 0.15, 0.01]
  - id: tin-1
    category: tin
    contents: buttons
    position: [-0.40, 0.50, 0.02]
  - id: chalk-1
    category: chalk
    kind: "tailor's"
    position: [0.05, 0.10, 0.005]
  - id: mug-1
    category: mug
    contents: tea
    flavor: chamomile
    position: [0.45, 0.60, 0.05]
