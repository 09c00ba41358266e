name: "r2-terse-bench-tools"
batch: "reading-r2"
style: "terse-list"
description: "Workbench - hammer, two screwdrivers (one flat, one Phillips), tape measure, pliers, box of nails. Cordless drill at the back; spare battery beside it on its right."
requests:
  - text: "a screwdriver"
    targets: ["sd-flat", "sd-ph"]
  - text: "the Phillips screwdriver"
    targets: ["sd-ph"]
  - text: "something I can measure with"
    targets: ["tape-1"]
  - text: "the nails"
    targets: ["box-1"]
objects:
  - id: "hammer-1"
    category: "hammer"
    position: [-0.35, 0.3, 0.02]
  - id: "sd-flat"
    category: "screwdriver"
    position: [-0.15, 0.25, 0.015]
    kind: "flat"
  - id: "sd-ph"
    category: "screwdriver"
    position: [-0.05, 0.25, 0.015]
    kind: "phillips"
  - id: "tape-1"
    category: "tape measure"
    position: [0.12, 0.3, 0.03]
  - id: "pliers-1"
    category: "pliers"
    position: [0.3, 0.25, 0.01]
  - id: "box-1"
    category: "box"
    position: [0.38, 0.45, 0.03]
    contents: "nail"
  - id: "drill-1"
    category: "drill"
    position: [0.0, 0.7, 0.1]
    kind: "cordless"
  - id: "battery-1"
    category: "battery"
    position: [0.16, 0.7, 0.03]
    state: "spare"
