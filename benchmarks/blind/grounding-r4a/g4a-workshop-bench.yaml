name: g4a-workshop-bench
batch: "grounding-r4a"
description: >
  A workshop bench holds a claw hammer, a Phillips screwdriver, a flathead
  screwdriver, a DeWalt cordless drill, a tape measure, a box cutter, a tub of
  wood glue, an old coffee can full of nails, a roll of duct tape, a pair of
  safety glasses and a can of WD-40.
requests:
  - text: this hinge squeaks like crazy, got anything that'll shut it up?
    kind: use
    targets: [spray-1]
  - text: hand me a screwdriver
    kind: category
    targets: [screwdriver-1, screwdriver-2]
  - text: the screwdriver with the cross-shaped tip, not the flat one
    kind: combined
    targets: [screwdriver-1]
  - text: pass the DeWalt
    kind: brand
    targets: [drill-1]
  - text: I'm about to start sanding and I'd like to keep my eyes
    kind: need
    targets: [glasses-1]
  - text: the tape measure or a ruler, whichever's closer
    kind: alternative
    targets: [tape-measure-1]
    why: there is no ruler, so only the tape measure fits
  - text: I need something sticky
    kind: property
    targets: [glue-1, duct-tape-1]
  - text: the nut on the vice is loose, what can I tighten it with?
    kind: use
    targets: []
    why: there is no wrench, spanner or pliers on the bench
objects:
  - id: hammer-1
    category: hammer
    kind: claw hammer
    position: [-0.50, 0.25, 0.02]
  - id: screwdriver-1
    category: screwdriver
    kind: phillips
    position: [-0.38, 0.15, 0.01]
  - id: screwdriver-2
    category: screwdriver
    kind: flathead
    position: [-0.32, 0.17, 0.01]
  - id: drill-1
    category: drill
    brand: dewalt
    kind: cordless
    position: [-0.15, 0.40, 0.10]
  - id: tape-measure-1
    category: tape measure
    position: [0.00, 0.15, 0.03]
  - id: cutter-1
    category: box cutter
    position: [0.10, 0.12, 0.01]
  - id: glue-1
    category: tub
    contents: wood glue
    position: [0.20, 0.35, 0.05]
  - id: can-1
    category: can
    contents: nails
    position: [0.35, 0.45, 0.07]
  - id: duct-tape-1
    category: duct tape
    position: [0.30, 0.20, 0.03]
  - id: glasses-1
    category: safety glasses
    position: [0.45, 0.10, 0.02]
  - id: spray-1
    category: spray can
    brand: wd-40
    position: [0.55, 0.35, 0.10]
