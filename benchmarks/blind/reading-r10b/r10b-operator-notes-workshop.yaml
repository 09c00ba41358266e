name: r10b-operator-notes-workshop
batch: "reading-r10b"
style: "operator-notes"
description: >
  Workbench, otherwise clear. Claw hammer front left, head pointing right.
  Two screwdrivers directly behind the hammer: flathead on the left, Phillips
  on the right. Tape measure front centre. Centre back: small box of screws,
  lid closed, with a second box (nails) placed on top of it. Cordless drill at
  the far right, battery pack removed and lying in front of the drill. Safety
  glasses resting on top of the drill.
requests:
  - text: hand me a screwdriver
    targets: [screwdriver-1, screwdriver-2]
  - text: the Phillips
    targets: [screwdriver-2]
  - text: I need the box of screws
    targets: [box-1]
  - text: the box that's on top
    targets: [box-2]
  - text: pass me the drill
    targets: [drill-1]
  - text: the battery
    targets: [battery-1]
objects:
  - id: hammer-1
    category: hammer
    position: [-0.4, 0.12, 0.02]
    kind: claw
  - id: screwdriver-1
    category: screwdriver
    position: [-0.45, 0.3, 0.015]
    kind: flathead
  - id: screwdriver-2
    category: screwdriver
    position: [-0.35, 0.3, 0.015]
    kind: phillips
  - id: tape-1
    category: tape measure
    position: [0.0, 0.12, 0.03]
  - id: box-1
    category: box
    position: [0.0, 0.7, 0.025]
    contents: screws
    size: small
    state: closed
  - id: box-2
    category: box
    position: [0.0, 0.7, 0.075]
    rests_on: box-1
    contents: nails
  - id: drill-1
    category: drill
    position: [0.45, 0.5, 0.06]
    kind: cordless
  - id: battery-1
    category: battery
    position: [0.45, 0.3, 0.03]
    kind: battery pack
  - id: glasses-1
    category: safety glasses
    position: [0.45, 0.5, 0.13]
    rests_on: drill-1
