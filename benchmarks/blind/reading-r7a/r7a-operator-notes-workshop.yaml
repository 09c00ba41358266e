name: r7a-operator-notes-workshop
batch: "reading-r7a"
style: "operator-notes"
description: >
  Workbench approx 1.2 m wide.
  Far left, back: cordless drill on its side, battery attached.
  Directly in front of drill: 2 clamps, both orange.
  Centre: pine plank, approx 60 cm long, lying flat; on top of plank a carpenter's pencil (left end) and a steel rule (right end).
  Right front: safety glasses.
  Right back: box of screws, lid open.
requests:
  - text: hand me a clamp
    targets: [clamp-1, clamp-2]
  - text: the plank
    targets: [plank-1]
  - text: the steel rule
    targets: [rule-1]
  - text: safety glasses please
    targets: [glasses-1]
  - text: the box of screws
    targets: [box-1]
  - text: the pencil
    targets: [pencil-1]
objects:
  - id: drill-1
    category: drill
    kind: cordless
    state: on its side
    position: [-0.50, 0.65, 0.05]
  - id: clamp-1
    category: clamp
    color: orange
    position: [-0.52, 0.35, 0.03]
  - id: clamp-2
    category: clamp
    color: orange
    position: [-0.44, 0.33, 0.03]
  - id: plank-1
    category: plank
    material: pine
    position: [0.00, 0.40, 0.01]
  - id: pencil-1
    category: pencil
    kind: carpenter's
    position: [-0.20, 0.40, 0.025]
    rests_on: plank-1
  - id: rule-1
    category: ruler
    material: steel
    position: [0.20, 0.40, 0.022]
    rests_on: plank-1
  - id: glasses-1
    category: safety glasses
    position: [0.45, 0.10, 0.02]
  - id: box-1
    category: box
    contents: screws
    state: open
    position: [0.45, 0.65, 0.03]
