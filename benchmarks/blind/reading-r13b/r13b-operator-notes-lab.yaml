name: r13b-operator-notes-lab
batch: "reading-r13b"
style: "operator-notes"
description: >
  Bench 3, state at 14:20, viewed from the front edge. Far left: one test tube rack
  holding four tubes in slots 1-4, numbered left to right. Tubes 1 and 3 contain a
  clear liquid, tube 2 a blue liquid, tube 4 is empty. Centre front: one 250 ml
  beaker, empty. Centre back: hot plate, switched off. Right front: two pipettes
  lying parallel, front to back; the left one is glass, the right one plastic. Right
  back corner: one wash bottle labelled ethanol. Between the beaker and the
  pipettes: one pair of blue nitrile gloves, flat. Nothing on top of the hot plate.
requests:
  - text: the test tube with the blue liquid
    targets: [tube-2]
  - text: give me an empty test tube
    targets: [tube-4]
  - text: a tube with the clear stuff in it
    targets: [tube-1, tube-3]
  - text: hand me the glass pipette
    targets: [pipette-1]
  - text: a pipette
    targets: [pipette-1, pipette-2]
  - text: the ethanol
    targets: [bottle-1]
  - text: the beaker
    targets: [beaker-1]
objects:
  - id: rack-1
    category: test tube rack
    position: [-0.50, 0.35, 0.05]
  - id: tube-1
    category: test tube
    position: [-0.56, 0.35, 0.08]
    in: rack-1
    contents: clear liquid
  - id: tube-2
    category: test tube
    position: [-0.52, 0.35, 0.08]
    in: rack-1
    contents: blue liquid
  - id: tube-3
    category: test tube
    position: [-0.48, 0.35, 0.08]
    in: rack-1
    contents: clear liquid
  - id: tube-4
    category: test tube
    position: [-0.44, 0.35, 0.08]
    in: rack-1
    state: empty
  - id: beaker-1
    category: beaker
    position: [0.00, 0.20, 0.05]
    capacity: 250 ml
    state: empty
  - id: hotplate-1
    category: hot plate
    position: [0.00, 0.60, 0.04]
    state: "off"
  - id: pipette-1
    category: pipette
    position: [0.35, 0.22, 0.01]
    material: glass
  - id: pipette-2
    category: pipette
    position: [0.40, 0.22, 0.01]
    material: plastic
  - id: bottle-1
    category: wash bottle
    position: [0.55, 0.65, 0.09]
    label: ethanol
  - id: gloves-1
    category: gloves
    position: [0.18, 0.22, 0.005]
    color: blue
    material: nitrile
