name: r6b-operator-notes-workshop
batch: "reading-r6b"
style: "operator-notes"
description: >
  Workbench A. Front edge, left to right: claw hammer, tape measure (yellow),
  safety glasses. Back left: cordless drill, standing upright on its battery.
  Back centre: small parts box, lid closed, contains screws. On top of the parts
  box: 2 screwdrivers, 1 flathead and 1 Phillips, both with red handles. Back
  right: roll of silver duct tape. Pencil to the right of the tape, at the very
  end of the bench.
requests:
  - text: the phillips screwdriver
    targets: [screwdriver-2]
  - text: a screwdriver
    targets: [screwdriver-1, screwdriver-2]
  - text: the box of screws
    targets: [box-1]
  - text: pass me the tape
    targets: [tapemeasure-1, tape-1]
  - text: the thing furthest to the right at the back
    targets: [pencil-1]
  - text: the drill
    targets: [drill-1]
objects:
  - id: hammer-1
    category: hammer
    position: [-0.40, 0.10, 0.02]
    kind: claw
  - id: tapemeasure-1
    category: tape measure
    position: [0.00, 0.10, 0.03]
    color: yellow
  - id: glasses-1
    category: safety glasses
    position: [0.40, 0.10, 0.03]
  - id: drill-1
    category: drill
    position: [-0.40, 0.50, 0.12]
    kind: cordless
    state: upright
  - id: box-1
    category: parts box
    position: [0.00, 0.50, 0.04]
    size: small
    state: closed
    contents: screws
  - id: screwdriver-1
    category: screwdriver
    position: [-0.03, 0.50, 0.09]
    rests_on: box-1
    kind: flathead
    color: red
  - id: screwdriver-2
    category: screwdriver
    position: [0.03, 0.50, 0.09]
    rests_on: box-1
    kind: phillips
    color: red
  - id: tape-1
    category: duct tape
    position: [0.35, 0.50, 0.03]
    color: silver
  - id: pencil-1
    category: pencil
    position: [0.55, 0.50, 0.005]
