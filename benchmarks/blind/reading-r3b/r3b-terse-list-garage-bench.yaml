name: "r3b-terse-list-garage-bench"
style: "terse-list"
batch: "reading-r3b"
description: >
  workbench: claw hammer far left. three screwdrivers in a row in the middle,
  red red yellow. tape measure, tin of screws next to it. pliers back right.
  oily rag front right.
requests:
  - text: "the yellow screwdriver"
    targets: ["sd-3"]
  - text: "a red screwdriver"
    targets: ["sd-1", "sd-2"]
  - text: "need something to measure with"
    targets: ["tape-1"]
  - text: "pliers"
    targets: ["pliers-1"]
  - text: "the screws"
    targets: ["tin-1"]
objects:
  - id: "hammer-1"
    category: "hammer"
    position: [-0.5, 0.3, 0.02]
    kind: "claw"
  - id: "sd-1"
    category: "screwdriver"
    position: [-0.1, 0.3, 0.015]
    color: "red"
  - id: "sd-2"
    category: "screwdriver"
    position: [0.0, 0.3, 0.015]
    color: "red"
  - id: "sd-3"
    category: "screwdriver"
    position: [0.1, 0.3, 0.015]
    color: "yellow"
  - id: "tape-1"
    category: "tape measure"
    position: [0.25, 0.35, 0.03]
  - id: "tin-1"
    category: "tin"
    position: [0.35, 0.35, 0.03]
    contents: "screws"
  - id: "pliers-1"
    category: "pliers"
    position: [0.45, 0.6, 0.01]
  - id: "rag-1"
    category: "rag"
    position: [0.45, 0.1, 0.01]
    state: "oily"
