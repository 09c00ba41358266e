name: r14a-operator-notes-workbench
batch: "reading-r14a"
style: "operator-notes"
description: >
  Workbench, operator side. Front left: claw hammer, head pointing right.
  Immediately behind the hammer, two screwdrivers side by side: flathead
  (yellow handle) on the left, Phillips (red handle) on the right. Front
  centre: tape measure. Back centre: box of wood screws, lid closed. Right
  side: cordless drill lying on its side, battery fitted; one spare battery
  in front of it. Back right: pine offcut, approx. 40 cm, with a carpenter's
  pencil resting on top.
requests:
  - text: a screwdriver
    targets: [screwdriver-1, screwdriver-2]
  - text: the Phillips
    targets: [screwdriver-2]
  - text: the one with the yellow handle
    targets: [screwdriver-1]
  - text: the pencil
    targets: [pencil-1]
  - text: that bit of pine
    targets: [wood-1]
  - text: the spare battery
    targets: [battery-1]
  - text: the hammer
    targets: [hammer-1]
objects:
  - id: hammer-1
    category: hammer
    position: [-0.40, 0.15, 0.02]
    kind: claw
  - id: screwdriver-1
    category: screwdriver
    position: [-0.45, 0.30, 0.015]
    kind: flathead
    handle: yellow
  - id: screwdriver-2
    category: screwdriver
    position: [-0.38, 0.30, 0.015]
    kind: phillips
    handle: red
  - id: tape-1
    category: tape measure
    position: [0.0, 0.15, 0.03]
  - id: box-1
    category: box
    position: [0.0, 0.60, 0.04]
    contents: wood screws
    state: closed
  - id: drill-1
    category: drill
    position: [0.40, 0.35, 0.05]
    kind: cordless
    state: on its side
  - id: battery-1
    category: battery
    position: [0.40, 0.18, 0.03]
    kind: spare
  - id: wood-1
    category: offcut
    position: [0.40, 0.62, 0.02]
    material: pine
    length: 40 cm
  - id: pencil-1
    category: pencil
    position: [0.40, 0.62, 0.045]
    rests_on: wood-1
    kind: carpenter's
