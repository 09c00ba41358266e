name: "r3b-operator-notes-pcb-station"
style: "operator-notes"
batch: "reading-r3b"
description: >
  Rework station B, state at end of shift. Soldering iron resting in its
  holder, back left, approx. 10 cm from the left edge. Reel of solder directly
  right of the holder, 5 cm gap. Centre of bench: stack of 3 green PCBs; the
  top board carries a red sticker (failed QC), the two below are unmarked.
  Yellow digital multimeter, front left, 15 cm from the front edge. Two pairs
  of tweezers, front right, laid parallel: straight tip on the left, curved
  tip on the right. Fume extractor is on the shelf above, not on the bench.
requests:
  - text: "the board with the red sticker"
    targets: ["pcb-3"]
  - text: "the bottom board in the stack"
    targets: ["pcb-1"]
  - text: "the curved tweezers"
    targets: ["tweezers-2"]
  - text: "the soldering iron"
    targets: ["iron-1"]
  - text: "the fume extractor"
    targets: []
objects:
  - id: "holder-1"
    category: "holder"
    position: [-0.5, 0.6, 0.03]
  - id: "iron-1"
    category: "soldering iron"
    position: [-0.5, 0.6, 0.07]
    rests_on: "holder-1"
  - id: "reel-1"
    category: "reel"
    position: [-0.38, 0.6, 0.03]
    contents: "solder"
  - id: "pcb-1"
    category: "circuit board"
    position: [0.0, 0.4, 0.005]
    color: "green"
  - id: "pcb-2"
    category: "circuit board"
    position: [0.0, 0.4, 0.015]
    rests_on: "pcb-1"
    color: "green"
  - id: "pcb-3"
    category: "circuit board"
    position: [0.0, 0.4, 0.025]
    rests_on: "pcb-2"
    color: "green"
    state: "failed qc"
  - id: "meter-1"
    category: "multimeter"
    position: [-0.45, 0.15, 0.03]
    color: "yellow"
    kind: "digital"
  - id: "tweezers-1"
    category: "tweezers"
    position: [0.35, 0.15, 0.005]
    shape: "straight"
  - id: "tweezers-2"
    category: "tweezers"
    position: [0.42, 0.15, 0.005]
    shape: "curved"
