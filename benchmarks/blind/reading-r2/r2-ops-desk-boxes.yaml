name: "r2-ops-desk-boxes"
batch: "reading-r2"
style: "operator-notes"
description: "Desk, packing station. Two cardboard boxes stacked at x = -0.25, y = 0.50: the larger box on the desk, the smaller box on top of it. One roll of packing tape sitting on top of the small box. Box cutter 0.15 m right of the stack, blade retracted. Label printer 0.30 m right of centre, 0.40 m out. Three shipping labels in a row in front of the printer, 0.06 m apart."
requests:
  - text: "the big box"
    targets: ["box-large"]
  - text: "the tape"
    targets: ["tape-1"]
  - text: "a label"
    targets: ["label-1", "label-2", "label-3"]
  - text: "something to cut with"
    targets: ["cutter-1"]
objects:
  - id: "box-large"
    category: "box"
    position: [-0.25, 0.5, 0.1]
    material: "cardboard"
    size: 2
  - id: "box-small"
    category: "box"
    position: [-0.25, 0.5, 0.25]
    rests_on: "box-large"
    material: "cardboard"
    size: 1
  - id: "tape-1"
    category: "tape"
    position: [-0.25, 0.5, 0.325]
    rests_on: "box-small"
    kind: "packing"
  - id: "cutter-1"
    category: "box cutter"
    position: [-0.1, 0.5, 0.01]
    state: "retracted"
  - id: "printer-1"
    category: "label printer"
    position: [0.3, 0.4, 0.05]
  - id: "label-1"
    category: "label"
    position: [0.24, 0.25, 0.001]
    kind: "shipping"
  - id: "label-2"
    category: "label"
    position: [0.3, 0.25, 0.001]
    kind: "shipping"
  - id: "label-3"
    category: "label"
    position: [0.36, 0.25, 0.001]
    kind: "shipping"
