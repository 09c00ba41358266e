name: r13a-terse-list-workbench
batch: "reading-r13a"
style: "terse-list"
description: >
  claw hammer. tape measure. box of screws. small screwdriver and a large one.
  safety glasses, two clamps, bottle of wood glue, pencil
requests:
  - text: "the big screwdriver"
    targets: [screwdriver-2]
  - text: "a screwdriver"
    targets: [screwdriver-1, screwdriver-2]
  - text: "grab me a clamp"
    targets: [clamp-1, clamp-2]
  - text: "the screws"
    targets: [box-1]
  - text: "where's the glue"
    targets: [bottle-1]
  - text: "pencil"
    targets: [pencil-1]
objects:
  - id: hammer-1
    category: hammer
    position: [-0.45, 0.30, 0.02]
    kind: claw
  - id: tape-measure-1
    category: tape measure
    position: [-0.25, 0.40, 0.03]
  - id: box-1
    category: box
    position: [0.00, 0.55, 0.03]
    contents: screws
  - id: screwdriver-1
    category: screwdriver
    position: [0.15, 0.20, 0.01]
    size: 1
  - id: screwdriver-2
    category: screwdriver
    position: [0.22, 0.22, 0.015]
    size: 2
  - id: glasses-1
    category: safety glasses
    position: [0.40, 0.50, 0.03]
  - id: clamp-1
    category: clamp
    position: [-0.10, 0.20, 0.03]
  - id: clamp-2
    category: clamp
    position: [-0.02, 0.18, 0.03]
  - id: bottle-1
    category: bottle
    position: [0.35, 0.65, 0.08]
    contents: wood glue
  - id: pencil-1
    category: pencil
    position: [0.10, 0.35, 0.005]
