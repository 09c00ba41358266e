name: g14b-workshop-bench
batch: "grounding-r14b"
description: >
  A workshop bench holds a claw hammer, a Phillips screwdriver, a flathead
  screwdriver, a DeWalt cordless drill, a tape measure, a box cutter, a jar of
  screws, a roll of duct tape, a pair of safety glasses, a can of WD-40, and a
  pencil.
requests:
  - text: "Got anything I can slice open this cardboard box with?"
    kind: use
    targets: [box-cutter-1]
  - text: "This hinge squeaks every time the door moves and it's driving me mad."
    kind: need
    targets: [can-1]
    why: "WD-40 lubricates a squeaky hinge."
  - text: "Pass me the DeWalt."
    kind: brand
    targets: [drill-1]
  - text: "Some tape. Not the tape measure, the sticky kind."
    kind: negation
    targets: [duct-tape-1]
  - text: "Hand me either the hammer or the drill."
    kind: alternative
    targets: [hammer-1, drill-1]
  - text: "I want whatever runs on a battery."
    kind: property
    targets: [drill-1]
    why: "The drill is cordless."
  - text: "I need a screwdriver with a flat tip."
    kind: combined
    targets: [screwdriver-2]
  - text: "Where's the thing I marked the cut line with? Pass it back."
    kind: reference
    targets: [pencil-1]
objects:
  - id: hammer-1
    category: hammer
    kind: claw hammer
    position: [-0.50, 0.25, 0.02]
  - id: screwdriver-1
    category: screwdriver
    kind: phillips
    position: [-0.38, 0.18, 0.01]
  - id: screwdriver-2
    category: screwdriver
    kind: flathead
    position: [-0.32, 0.20, 0.01]
  - id: drill-1
    category: drill
    brand: dewalt
    kind: cordless
    position: [-0.15, 0.45, 0.10]
  - id: tape-measure-1
    category: tape measure
    position: [0.00, 0.20, 0.03]
  - id: box-cutter-1
    category: box cutter
    position: [0.10, 0.15, 0.01]
  - id: jar-1
    category: jar
    contents: screws
    position: [0.20, 0.50, 0.06]
  - id: duct-tape-1
    category: duct tape
    position: [0.30, 0.30, 0.03]
  - id: safety-glasses-1
    category: safety glasses
    position: [0.40, 0.20, 0.02]
  - id: can-1
    category: can
    brand: wd-40
    contents: lubricant
    position: [0.48, 0.50, 0.10]
  - id: pencil-1
    category: pencil
    position: [0.05, 0.32, 0.01]
