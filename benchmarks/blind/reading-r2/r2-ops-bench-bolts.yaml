name: "r2-ops-bench-bolts"
batch: "reading-r2"
style: "operator-notes"
description: "Bench, origin at near edge centre. Blue parts bin 0.35 m out, 0.20 m left of centre; contains four hex bolts. Grey bin at the same depth, 0.20 m right of centre, empty. Socket wrench 0.15 m in front of the grey bin. Two washers lying flat on the bench between the bins, 5 cm apart. Safety glasses at the back right, approx. 0.65 m out, 0.45 m right."
requests:
  - text: "a bolt"
    targets: ["bolt-1", "bolt-2", "bolt-3", "bolt-4"]
  - text: "the empty bin"
    targets: ["bin-grey"]
  - text: "a washer"
    targets: ["washer-1", "washer-2"]
  - text: "something to protect my eyes"
    targets: ["glasses-1"]
objects:
  - id: "bin-blue"
    category: "bin"
    position: [-0.2, 0.35, 0.05]
    color: "blue"
  - id: "bolt-1"
    category: "bolt"
    position: [-0.23, 0.33, 0.02]
    in: "bin-blue"
    kind: "hex"
  - id: "bolt-2"
    category: "bolt"
    position: [-0.17, 0.33, 0.02]
    in: "bin-blue"
    kind: "hex"
  - id: "bolt-3"
    category: "bolt"
    position: [-0.23, 0.37, 0.02]
    in: "bin-blue"
    kind: "hex"
  - id: "bolt-4"
    category: "bolt"
    position: [-0.17, 0.37, 0.02]
    in: "bin-blue"
    kind: "hex"
  - id: "bin-grey"
    category: "bin"
    position: [0.2, 0.35, 0.05]
    color: "grey"
    state: "empty"
  - id: "wrench-1"
    category: "wrench"
    position: [0.2, 0.2, 0.015]
    kind: "socket"
  - id: "washer-1"
    category: "washer"
    position: [-0.025, 0.35, 0.002]
  - id: "washer-2"
    category: "washer"
    position: [0.025, 0.35, 0.002]
  - id: "glasses-1"
    category: "safety glasses"
    position: [0.45, 0.65, 0.02]
