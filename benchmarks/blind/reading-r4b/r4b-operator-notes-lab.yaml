name: r4b-operator-notes-lab
batch: "reading-r4b"
style: "operator-notes"
description: >
  Bench 3, 14:20. Front edge, left to right: pipette rack (empty), 250 ml beaker
  with clear liquid, 100 ml beaker (empty), wash bottle. Back row, left to right:
  centrifuge, lid closed; box of nitrile gloves; sample tray holding 4 tubes, caps
  on, labelled A to D left to right. Tube C cap cracked, do not use. One black
  marker lying on the tray rim.
requests:
  - text: the smaller beaker
    targets: [beaker-2]
  - text: tube B
    targets: [tube-2]
  - text: a sample tube that's OK to use
    targets: [tube-1, tube-2, tube-4]
  - text: the beaker with liquid in it
    targets: [beaker-1]
  - text: gloves
    targets: [box-1]
  - text: the marker
    targets: [marker-1]
  - text: hand me a pipette
    targets: []
objects:
  - {id: rack-1, category: pipette rack, state: empty, position: [-0.45, 0.15, 0.04]}
  - {id: beaker-1, category: beaker, volume: "250 ml", size: 2, contents: clear liquid, position: [-0.15, 0.15, 0.06]}
  - {id: beaker-2, category: beaker, volume: "100 ml", size: 1, state: empty, position: [0.10, 0.15, 0.04]}
  - {id: bottle-1, category: wash bottle, position: [0.40, 0.15, 0.08]}
  - {id: centrifuge-1, category: centrifuge, state: lid closed, position: [-0.40, 0.60, 0.12]}
  - {id: box-1, category: box, contents: nitrile gloves, position: [0.0, 0.60, 0.06]}
  - {id: tray-1, category: tray, kind: sample, position: [0.35, 0.60, 0.02]}
  - {id: tube-1, category: tube, label: a, in: tray-1, position: [0.29, 0.60, 0.05]}
  - {id: tube-2, category: tube, label: b, in: tray-1, position: [0.33, 0.60, 0.05]}
  - {id: tube-3, category: tube, label: c, state: cap cracked, in: tray-1, position: [0.37, 0.60, 0.05]}
  - {id: tube-4, category: tube, label: d, in: tray-1, position: [0.41, 0.60, 0.05]}
  - {id: marker-1, category: marker, color: black, rests_on: tray-1, position: [0.35, 0.55, 0.035]}
