name: r12b-operator-notes-lab-bench
batch: "reading-r12b"
style: "operator-notes"
description: >
  Bench 2, viewed from the stool side. Back left corner: microscope, eyepiece
  facing me. Front left: 250 ml beaker, roughly half full of clear liquid.
  Centre: test tube rack holding three tubes; caps left to right blue, blue, red.
  Immediately right of the rack: one pipette, lying flat. Front right: lab
  notebook, closed, with a pen lying on top of it. Behind the notebook: box of
  nitrile gloves. Back right corner: bottle of ethanol, capped.
requests:
  - text: the tube with the red cap
    targets: [tube-3]
  - text: give me a blue-capped tube
    targets: [tube-1, tube-2]
  - text: the notebook
    targets: [notebook-1]
  - text: hand me the ethanol
    targets: [bottle-1]
  - text: I need a pair of gloves
    targets: [box-1]
  - text: bring the beaker over
    targets: [beaker-1]
objects:
  - id: microscope-1
    category: microscope
    position: [-0.5, 0.7, 0.2]
  - id: beaker-1
    category: beaker
    position: [-0.45, 0.15, 0.05]
    capacity: 250 ml
    state: half full
    contents: clear liquid
  - id: rack-1
    category: test tube rack
    position: [0.0, 0.4, 0.05]
  - id: tube-1
    category: test tube
    position: [-0.04, 0.4, 0.08]
    in: rack-1
    cap_color: blue
  - id: tube-2
    category: test tube
    position: [0.0, 0.4, 0.08]
    in: rack-1
    cap_color: blue
  - id: tube-3
    category: test tube
    position: [0.04, 0.4, 0.08]
    in: rack-1
    cap_color: red
  - id: pipette-1
    category: pipette
    position: [0.15, 0.4, 0.01]
  - id: notebook-1
    category: notebook
    position: [0.4, 0.15, 0.01]
    state: closed
  - id: pen-1
    category: pen
    position: [0.4, 0.15, 0.025]
    rests_on: notebook-1
  - id: box-1
    category: box
    position: [0.4, 0.35, 0.05]
    contents: gloves
    kind: nitrile
  - id: bottle-1
    category: bottle
    position: [0.5, 0.7, 0.1]
    contents: ethanol
    state: capped
