name: r7b-operator-notes-workshop
batch: "reading-r7b"
style: "operator-notes"
description: >
  Workbench, approx 1.2 m wide. Front left: claw hammer, head pointing right.
  Front centre: yellow tape measure. Front right: 2 screwdrivers side by side,
  flathead on the left, Phillips on the right. Back left: toolbox, closed, with
  a pair of safety glasses lying on its lid. Back centre: coffee can with
  screws in it. Back right: cordless drill standing upright, battery attached.
requests:
  - text: a screwdriver
    targets: [screwdriver-1, screwdriver-2]
  - text: the Phillips
    targets: [screwdriver-2]
  - text: get me the toolbox
    targets: [toolbox-1]
  - text: the can of screws
    targets: [can-1]
  - text: the drill
    targets: [drill-1]
  - text: the thing on top of the toolbox
    targets: [glasses-1]
objects:
  - id: hammer-1
    category: hammer
    position: [-0.45, 0.15, 0.02]
    kind: claw
  - id: tape-measure-1
    category: tape measure
    position: [0.0, 0.15, 0.03]
    color: yellow
  - id: screwdriver-1
    category: screwdriver
    position: [0.38, 0.15, 0.01]
    kind: flathead
  - id: screwdriver-2
    category: screwdriver
    position: [0.46, 0.15, 0.01]
    kind: phillips
  - id: toolbox-1
    category: toolbox
    position: [-0.40, 0.55, 0.12]
    state: closed
  - id: glasses-1
    category: safety glasses
    position: [-0.40, 0.55, 0.26]
    rests_on: toolbox-1
  - id: can-1
    category: can
    position: [0.0, 0.55, 0.08]
    kind: coffee
    contents: screws
  - id: drill-1
    category: drill
    position: [0.42, 0.55, 0.12]
    kind: cordless
