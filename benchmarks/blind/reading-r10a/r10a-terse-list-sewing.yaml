name: r10a-terse-list-sewing
batch: "reading-r10a"
style: "terse-list"
description: >
  Craft table: scissors; pincushion; three spools of thread, red, white and navy;
  tape measure; thimble; half-finished cushion cover; seam ripper.
requests:
  - text: the red thread
    targets: [spool-1]
  - text: I need some thread
    targets: [spool-1, spool-2, spool-3]
  - text: scissors
    targets: [scissors-1]
  - text: hand me the thimble
    targets: [thimble-1]
  - text: the navy one
    targets: [spool-3]
  - text: pass the tape measure
    targets: [tape-1]
objects:
  - id: scissors-1
    category: scissors
    position: [-0.4, 0.25, 0.01]
  - id: pincushion-1
    category: pincushion
    position: [-0.2, 0.5, 0.03]
  - id: spool-1
    category: spool
    position: [0.05, 0.55, 0.025]
    color: red
  - id: spool-2
    category: spool
    position: [0.11, 0.55, 0.025]
    color: white
  - id: spool-3
    category: spool
    position: [0.17, 0.55, 0.025]
    color: navy
  - id: tape-1
    category: tape measure
    position: [0.35, 0.3, 0.02]
  - id: thimble-1
    category: thimble
    position: [0.25, 0.2, 0.01]
  - id: cover-1
    category: cushion cover
    position: [0.0, 0.3, 0.01]
    state: half-finished
  - id: ripper-1
    category: seam ripper
    position: [-0.15, 0.15, 0.005]
