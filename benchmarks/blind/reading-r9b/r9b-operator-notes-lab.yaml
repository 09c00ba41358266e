name: r9b-operator-notes-lab
batch: "reading-r9b"
style: "operator-notes"
description: >
  Lab bench, viewed from the operator side. Front left: pipette rack with 3 pipettes. Front
  centre: one 250 ml beaker, empty. Front right: notebook, closed, with a black pen on top.
  Back left: microscope. Back centre: two sample vials, the left one labelled A, the right one
  labelled B. Back right: roll of paper towels, on its side. Bench otherwise clear.
requests:
  - text: bring vial B
    targets: [vial-2]
  - text: a sample vial
    targets: [vial-1, vial-2]
  - text: the notebook
    targets: [notebook-1]
  - text: hand me a pipette
    targets: [pipette-1, pipette-2, pipette-3]
  - text: the pen on the notebook
    targets: [pen-1]
objects:
  - {id: rack-1, category: pipette rack, position: [-0.35, 0.12, 0.04]}
  - {id: pipette-1, category: pipette, in: rack-1, position: [-0.38, 0.12, 0.1]}
  - {id: pipette-2, category: pipette, in: rack-1, position: [-0.35, 0.12, 0.1]}
  - {id: pipette-3, category: pipette, in: rack-1, position: [-0.32, 0.12, 0.1]}
  - {id: beaker-1, category: beaker, volume: 250 ml, state: empty, position: [0.0, 0.12, 0.05]}
  - {id: notebook-1, category: notebook, state: closed, position: [0.35, 0.12, 0.01]}
  - {id: pen-1, category: pen, color: black, rests_on: notebook-1, position: [0.35, 0.12, 0.025]}
  - {id: microscope-1, category: microscope, position: [-0.35, 0.5, 0.18]}
  - {id: vial-1, category: vial, label: a, position: [-0.03, 0.5, 0.03]}
  - {id: vial-2, category: vial, label: b, position: [0.03, 0.5, 0.03]}
  - {id: towels-1, category: paper towels, kind: roll, position: [0.35, 0.5, 0.06]}
