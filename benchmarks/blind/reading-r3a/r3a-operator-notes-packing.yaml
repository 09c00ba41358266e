name: "r3a-operator-notes-packing"
style: "operator-notes"
batch: "reading-r3a"
description: >
  Packing station 4, state at 14:10. Back edge (y≈0.70 m), left to right:
  three shipping boxes - small (x≈-0.35), medium (x≈0.00), large (x≈+0.35).
  Medium box is open, flaps up; small and large are taped shut. Front row
  (y≈0.25 m), left to right, roughly 0.2 m apart: label printer, postal scale,
  box cutter, black marker. Tape gun on its own at far left, x≈-0.55, y≈0.45.
requests:
  - text: "the open box"
    targets: ["box-2"]
  - text: "the biggest box"
    targets: ["box-3"]
  - text: "the third thing from the left at the front"
    targets: ["cutter-1"]
  - text: "the tape gun"
    targets: ["gun-1"]
  - text: "a box that's still sealed"
    targets: ["box-1", "box-3"]
objects:
  - id: "box-1"
    category: "box"
    position: [-0.35, 0.70, 0.08]
    size: 1
    state: "taped shut"
  - id: "box-2"
    category: "box"
    position: [0.00, 0.70, 0.12]
    size: 2
    state: "open"
  - id: "box-3"
    category: "box"
    position: [0.35, 0.70, 0.16]
    size: 3
    state: "taped shut"
  - id: "printer-1"
    category: "label printer"
    position: [-0.30, 0.25, 0.05]
  - id: "scale-1"
    category: "scale"
    position: [-0.10, 0.25, 0.02]
    kind: "postal"
  - id: "cutter-1"
    category: "box cutter"
    position: [0.10, 0.25, 0.01]
  - id: "marker-1"
    category: "marker"
    position: [0.30, 0.25, 0.01]
    color: "black"
  - id: "gun-1"
    category: "tape gun"
    position: [-0.55, 0.45, 0.05]
