name: "g3a-workshop-bench"
batch: "grounding-r3a"
description: >
  A workshop bench with a claw hammer, a red Phillips screwdriver, a yellow
  flathead screwdriver, an adjustable wrench, a pair of pliers, a Stanley tape
  measure, a can of WD-40, a small plastic box of screws, a utility knife and
  a pair of work gloves.
requests:
  - text: "pass me a screwdriver, not the flat one"
    kind: "negation"
    targets: ["screwdriver-1"]
  - text: "this hinge is squeaking like crazy"
    kind: "need"
    targets: ["wd40-1"]
    why: "a squeaky hinge needs lubricant"
  - text: "need something to bang this nail in with"
    kind: "use"
    targets: ["hammer-1"]
  - text: "careful, is there anything sharp on there? I need to score this drywall"
    kind: "property"
    targets: ["knife-1"]
  - text: "the thing I measured the board with a minute ago, where'd it go"
    kind: "reference"
    targets: ["tape-2"]
  - text: "pliers or the wrench, whichever's closer"
    kind: "alternative"
    targets: ["pliers-1", "wrench-1"]
objects:
  - id: "hammer-1"
    category: "hammer"
    kind: "claw"
    position: [-0.5, 0.3, 0.02]
  - id: "screwdriver-1"
    category: "screwdriver"
    kind: "phillips"
    color: "red"
    position: [-0.3, 0.15, 0.015]
  - id: "screwdriver-2"
    category: "screwdriver"
    kind: "flathead"
    color: "yellow"
    position: [-0.22, 0.18, 0.015]
  - id: "wrench-1"
    category: "wrench"
    kind: "adjustable"
    position: [0.0, 0.25, 0.01]
  - id: "pliers-1"
    category: "pliers"
    position: [0.12, 0.2, 0.01]
  - id: "tape-2"
    category: "tape measure"
    brand: "stanley"
    position: [0.3, 0.35, 0.03]
  - id: "wd40-1"
    category: "can"
    brand: "wd-40"
    contents: "lubricant"
    position: [0.5, 0.55, 0.1]
  - id: "box-1"
    category: "box"
    material: "plastic"
    contents: "screws"
    position: [-0.1, 0.55, 0.03]
  - id: "knife-1"
    category: "utility knife"
    position: [0.4, 0.15, 0.01]
  - id: "gloves-1"
    category: "work gloves"
    position: [0.2, 0.6, 0.02]
