name: "r2-digits-bench-screws"
batch: "reading-r2"
style: "digits"
description: "Bench, from left: half a dozen wood screws in a small tray; 2 hinges; a pair of pliers. In front, 3 drill bits laid out smallest to largest, left to right. One spirit level along the back. And a couple of wall plugs, front right."
requests:
  - text: "the largest drill bit"
    targets: ["bit-3"]
  - text: "a screw"
    targets: ["screw-1", "screw-2", "screw-3", "screw-4", "screw-5", "screw-6"]
  - text: "a hinge"
    targets: ["hinge-1", "hinge-2"]
  - text: "the pliers"
    targets: ["pliers-1"]
objects:
  - id: "tray-1"
    category: "tray"
    position: [-0.25, 0.4, 0.01]
  - id: "screw-1"
    category: "screw"
    position: [-0.3, 0.37, 0.02]
    in: "tray-1"
    kind: "wood"
  - id: "screw-2"
    category: "screw"
    position: [-0.25, 0.37, 0.02]
    in: "tray-1"
    kind: "wood"
  - id: "screw-3"
    category: "screw"
    position: [-0.2, 0.37, 0.02]
    in: "tray-1"
    kind: "wood"
  - id: "screw-4"
    category: "screw"
    position: [-0.3, 0.43, 0.02]
    in: "tray-1"
    kind: "wood"
  - id: "screw-5"
    category: "screw"
    position: [-0.25, 0.43, 0.02]
    in: "tray-1"
    kind: "wood"
  - id: "screw-6"
    category: "screw"
    position: [-0.2, 0.43, 0.02]
    in: "tray-1"
    kind: "wood"
  - id: "hinge-1"
    category: "hinge"
    position: [0.0, 0.45, 0.005]
  - id: "hinge-2"
    category: "hinge"
    position: [0.08, 0.45, 0.005]
  - id: "pliers-1"
    category: "pliers"
    position: [0.3, 0.45, 0.01]
  - id: "bit-1"
    category: "drill bit"
    position: [-0.06, 0.2, 0.004]
    size: 1
  - id: "bit-2"
    category: "drill bit"
    position: [0.0, 0.2, 0.005]
    size: 2
  - id: "bit-3"
    category: "drill bit"
    position: [0.06, 0.2, 0.006]
    size: 3
  - id: "level-1"
    category: "spirit level"
    position: [0.0, 0.7, 0.02]
  - id: "plug-1"
    category: "wall plug"
    position: [0.3, 0.2, 0.005]
  - id: "plug-2"
    category: "wall plug"
    position: [0.35, 0.2, 0.005]
