name: r9a-operator-notes-lab
batch: "reading-r9a"
style: "operator-notes"
description: >
  Lab bench, viewed from the stool side. Front left: test tube rack holding 4 test tubes, the
  two leftmost stoppered, the two on the right open. Centre back: one 250 ml beaker, empty. Right of
  the beaker: a 500 ml beaker half filled with clear liquid. Front right: pipette lying flat, tip
  pointing left. Far right corner: box of nitrile gloves, blue. Between rack and pipette, near
  edge: one pair of goggles.
requests:
  - text: the bigger beaker
    targets: [beaker-2]
  - text: a beaker
    targets: [beaker-1, beaker-2]
  - text: an open test tube
    targets: [tube-3, tube-4]
  - text: the leftmost test tube
    targets: [tube-1]
  - text: the pipette
    targets: [pipette-1]
  - text: gloves
    targets: [box-1]
objects:
  - id: rack-1
    category: test tube rack
    position: [-0.40, 0.12, 0.04]
  - id: tube-1
    category: test tube
    position: [-0.46, 0.12, 0.07]
    in: rack-1
    state: stoppered
  - id: tube-2
    category: test tube
    position: [-0.42, 0.12, 0.07]
    in: rack-1
    state: stoppered
  - id: tube-3
    category: test tube
    position: [-0.38, 0.12, 0.07]
    in: rack-1
    state: open
  - id: tube-4
    category: test tube
    position: [-0.34, 0.12, 0.07]
    in: rack-1
    state: open
  - id: beaker-1
    category: beaker
    position: [0.0, 0.50, 0.05]
    size: 250
    state: empty
  - id: beaker-2
    category: beaker
    position: [0.15, 0.50, 0.07]
    size: 500
    contents: clear liquid
    state: half full
  - id: pipette-1
    category: pipette
    position: [0.35, 0.12, 0.01]
  - id: box-1
    category: box
    position: [0.55, 0.60, 0.05]
    contents: nitrile gloves
    color: blue
  - id: goggles-1
    category: goggles
    position: [0.0, 0.05, 0.03]
