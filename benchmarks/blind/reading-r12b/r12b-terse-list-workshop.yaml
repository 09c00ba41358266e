name: r12b-terse-list-workshop
batch: "reading-r12b"
style: "terse-list"
description: >
  Hammer. Tape measure. Box of screws. Two clamps. Safety glasses, pencil,
  sanding block, cordless drill.
requests:
  - text: where are the screws
    targets: [box-1]
  - text: grab me a clamp
    targets: [clamp-1, clamp-2]
  - text: tape measure
    targets: [tape-1]
  - text: the safety glasses
    targets: [glasses-1]
  - text: pass me a screwdriver
    targets: []
objects:
  - id: hammer-1
    category: hammer
    position: [-0.45, 0.3, 0.02]
  - id: tape-1
    category: tape measure
    position: [-0.25, 0.2, 0.03]
  - id: box-1
    category: box
    position: [0.0, 0.5, 0.03]
    contents: screws
  - id: clamp-1
    category: clamp
    position: [0.3, 0.55, 0.04]
  - id: clamp-2
    category: clamp
    position: [0.4, 0.5, 0.04]
  - id: glasses-1
    category: safety glasses
    position: [0.15, 0.2, 0.02]
  - id: pencil-1
    category: pencil
    position: [-0.1, 0.15, 0.005]
  - id: block-1
    category: sanding block
    position: [0.45, 0.2, 0.02]
  - id: drill-1
    category: drill
    position: [-0.3, 0.6, 0.1]
    kind: cordless
