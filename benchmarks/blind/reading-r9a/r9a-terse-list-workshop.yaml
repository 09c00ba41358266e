name: r9a-terse-list-workshop
batch: "reading-r9a"
style: "terse-list"
description: >
  hammer, tape measure, box of nails, 2 screwdrivers (flat, phillips), pliers, pencil, safety glasses
requests:
  - text: the phillips screwdriver
    targets: [screwdriver-2]
  - text: a screwdriver
    targets: [screwdriver-1, screwdriver-2]
  - text: pass the tape measure
    targets: [tape-1]
  - text: the nails
    targets: [box-1]
  - text: the wrench
    targets: []
  - text: glasses
    targets: [glasses-1]
objects:
  - id: hammer-1
    category: hammer
    position: [-0.45, 0.30, 0.02]
  - id: tape-1
    category: tape measure
    position: [-0.20, 0.20, 0.03]
  - id: box-1
    category: box
    position: [0.0, 0.45, 0.04]
    contents: nails
  - id: screwdriver-1
    category: screwdriver
    position: [0.20, 0.15, 0.01]
    kind: flat
  - id: screwdriver-2
    category: screwdriver
    position: [0.25, 0.15, 0.01]
    kind: phillips
  - id: pliers-1
    category: pliers
    position: [0.40, 0.30, 0.01]
  - id: pencil-1
    category: pencil
    position: [0.10, 0.10, 0.01]
  - id: glasses-1
    category: safety glasses
    position: [0.45, 0.50, 0.02]
