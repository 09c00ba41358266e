name: "r3a-terse-list-workshop"
style: "terse-list"
batch: "reading-r3a"
description: >
  Hammer, two screwdrivers (flathead and phillips), tape measure, box of nails,
  pliers, spirit level, pencil, safety glasses. Hammer and level at the front,
  screwdrivers right of the hammer, rest at the back.
requests:
  - text: "the phillips screwdriver"
    targets: ["sd-2"]
  - text: "grab me a screwdriver"
    targets: ["sd-1", "sd-2"]
  - text: "the nails"
    targets: ["box-1"]
  - text: "an adjustable wrench"
    targets: []
  - text: "something to mark the wood with"
    targets: ["pencil-1"]
objects:
  - id: "hammer-1"
    category: "hammer"
    position: [-0.30, 0.25, 0.02]
  - id: "sd-1"
    category: "screwdriver"
    position: [-0.12, 0.25, 0.015]
    kind: "flathead"
  - id: "sd-2"
    category: "screwdriver"
    position: [-0.06, 0.25, 0.015]
    kind: "phillips"
  - id: "level-1"
    category: "spirit level"
    position: [0.25, 0.25, 0.02]
  - id: "tape-1"
    category: "tape measure"
    position: [-0.40, 0.65, 0.03]
  - id: "box-1"
    category: "box"
    position: [-0.15, 0.65, 0.03]
    contents: "nails"
  - id: "pliers-1"
    category: "pliers"
    position: [0.05, 0.65, 0.01]
  - id: "pencil-1"
    category: "pencil"
    position: [0.20, 0.65, 0.005]
  - id: "glasses-1"
    category: "safety glasses"
    position: [0.40, 0.65, 0.03]
