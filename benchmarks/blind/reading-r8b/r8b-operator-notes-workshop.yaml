name: r8b-operator-notes-workshop
batch: "reading-r8b"
style: "operator-notes"
description: >
  Workbench, viewed from the front edge. Back left: cordless drill, yellow,
  battery attached. Front left: tape measure, closed. Centre: two hammers
  side by side, claw hammer on the left, rubber mallet on the right. Back
  right: red toolbox, lid open; inside it are three screwdrivers (two
  flathead, one Phillips) and a box cutter. Front right: safety glasses,
  clear lenses. Nothing else on the bench.
requests:
  - text: the Phillips screwdriver
    targets: [screwdriver-3]
  - text: give me a flathead
    targets: [screwdriver-1, screwdriver-2]
  - text: I need a screwdriver
    targets: [screwdriver-1, screwdriver-2, screwdriver-3]
  - text: hand me a hammer
    targets: [hammer-1, mallet-1]
  - text: the claw hammer
    targets: [hammer-1]
  - text: box cutter
    targets: [box-cutter-1]
  - text: the tape measure
    targets: [tape-measure-1]
objects:
  - id: drill-1
    category: drill
    kind: cordless
    color: yellow
    state: battery attached
    position: [-0.45, 0.6, 0.1]
  - id: tape-measure-1
    category: tape measure
    state: closed
    position: [-0.45, 0.15, 0.03]
  - id: hammer-1
    category: hammer
    kind: claw
    position: [-0.08, 0.35, 0.02]
  - id: mallet-1
    category: mallet
    material: rubber
    position: [0.08, 0.35, 0.03]
  - id: toolbox-1
    category: toolbox
    color: red
    state: open
    position: [0.42, 0.6, 0.1]
  - id: screwdriver-1
    category: screwdriver
    kind: flathead
    in: toolbox-1
    position: [0.38, 0.58, 0.06]
  - id: screwdriver-2
    category: screwdriver
    kind: flathead
    in: toolbox-1
    position: [0.41, 0.58, 0.06]
  - id: screwdriver-3
    category: screwdriver
    kind: phillips
    in: toolbox-1
    position: [0.44, 0.58, 0.06]
  - id: box-cutter-1
    category: box cutter
    in: toolbox-1
    position: [0.47, 0.62, 0.06]
  - id: glasses-1
    category: safety glasses
    lenses: clear
    position: [0.42, 0.15, 0.02]
