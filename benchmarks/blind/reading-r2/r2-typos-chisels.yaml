name: "r2-typos-chisels"
batch: "reading-r2"
style: "typos"
description: "On the work bench theres a hamer, a box of nials, a tape mesure, and three chisles in a row from smalest to bigest going left to rihgt. Theres also a penicl at the far end on the right."
requests:
  - text: "the smallest chisel"
    targets: ["chisel-1"]
  - text: "the nails"
    targets: ["box-1"]
  - text: "a chisel"
    targets: ["chisel-1", "chisel-2", "chisel-3"]
  - text: "a saw"
    targets: []
objects:
  - id: "hammer-1"
    category: "hammer"
    position: [-0.4, 0.35, 0.02]
  - id: "box-1"
    category: "box"
    position: [-0.22, 0.5, 0.03]
    contents: "nail"
  - id: "tape-1"
    category: "tape measure"
    position: [-0.2, 0.25, 0.03]
  - id: "chisel-1"
    category: "chisel"
    position: [0.0, 0.35, 0.01]
    size: 1
  - id: "chisel-2"
    category: "chisel"
    position: [0.08, 0.35, 0.012]
    size: 2
  - id: "chisel-3"
    category: "chisel"
    position: [0.16, 0.35, 0.014]
    size: 3
  - id: "pencil-1"
    category: "pencil"
    position: [0.45, 0.35, 0.004]
