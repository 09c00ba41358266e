name: r14b-operator-notes-workshop
batch: "reading-r14b"
style: "operator-notes"
description: >-
  Workbench inventory, 14:20. Far left, back: cordless drill, battery attached.
  In front of the drill: 2 clamps, both orange, lying flat. Centre back: metal
  toolbox, lid closed; tape measure on the lid. Centre front: claw hammer,
  handle toward operator. To the right of the hammer: 3 screwdrivers in a line,
  L to R flathead, Phillips, flathead. Far right: old coffee can with assorted
  nails; safety glasses directly in front of the can.
requests:
  - text: a flathead screwdriver
    targets: [screwdriver-1, screwdriver-3]
  - text: the phillips
    targets: [screwdriver-2]
  - text: tape measure
    targets: [tape-measure-1]
  - text: bring me the toolbox
    targets: [toolbox-1]
  - text: one of the clamps
    targets: [clamp-1, clamp-2]
  - text: the can of nails
    targets: [can-1]
objects:
  - id: drill-1
    category: drill
    position: [-0.70, 0.60, 0.10]
    kind: cordless
  - id: clamp-1
    category: clamp
    position: [-0.72, 0.30, 0.02]
    color: orange
  - id: clamp-2
    category: clamp
    position: [-0.62, 0.28, 0.02]
    color: orange
  - id: toolbox-1
    category: toolbox
    position: [0.00, 0.60, 0.10]
    material: metal
    state: closed
  - id: tape-measure-1
    category: tape measure
    position: [0.00, 0.60, 0.22]
    rests_on: toolbox-1
  - id: hammer-1
    category: hammer
    position: [0.00, 0.20, 0.02]
    kind: claw
  - id: screwdriver-1
    category: screwdriver
    position: [0.15, 0.20, 0.01]
    kind: flathead
  - id: screwdriver-2
    category: screwdriver
    position: [0.22, 0.20, 0.01]
    kind: phillips
  - id: screwdriver-3
    category: screwdriver
    position: [0.29, 0.20, 0.01]
    kind: flathead
  - id: can-1
    category: can
    position: [0.70, 0.50, 0.08]
    kind: coffee
    state: old
    contents: nails
  - id: glasses-1
    category: safety glasses
    position: [0.70, 0.35, 0.02]
