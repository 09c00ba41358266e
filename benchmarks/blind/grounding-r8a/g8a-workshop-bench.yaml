name: g8a-workshop-bench
batch: "grounding-r8a"
description: >
  A workshop bench with a claw hammer, a Phillips screwdriver with a yellow
  handle, a flathead screwdriver with a red handle, a DeWalt cordless drill, a
  tape measure, a box cutter, a jar of assorted screws, a can of WD-40, a roll
  of duct tape, a pair of safety glasses, and a bottle of Gatorade.
requests:
  - text: Give me something to knock this nail in with.
    kind: use
    targets: [hammer-1]
  - text: Screwdriver. Not the Phillips.
    kind: negation
    targets: [screwdriver-2]
  - text: hand me something sharp
    kind: property
    targets: [box-cutter-1]
    why: the box cutter is the only thing with a blade
  - text: This hinge won't stop squeaking, it's driving me nuts.
    kind: need
    targets: [can-1]
  - text: Pass me the DeWalt, would you?
    kind: brand
    targets: [drill-1]
  - text: I need either the tape measure or the duct tape, whichever's closer.
    kind: alternative
    targets: [tape-measure-1, duct-tape-1]
  - text: Those screws over there, bring them here.
    kind: reference
    targets: [jar-1]
  - text: Is there a power tool here other than the DeWalt?
    kind: combined
    targets: []
    why: the drill is the only power tool on the bench
objects:
  - {id: hammer-1, category: hammer, kind: claw, position: [-0.50, 0.30, 0.02]}
  - {id: screwdriver-1, category: screwdriver, kind: phillips, color: yellow, position: [-0.35, 0.20, 0.02]}
  - {id: screwdriver-2, category: screwdriver, kind: flathead, color: red, position: [-0.30, 0.26, 0.02]}
  - {id: drill-1, category: drill, brand: dewalt, kind: cordless, position: [-0.10, 0.50, 0.10]}
  - {id: tape-measure-1, category: tape measure, position: [0.05, 0.22, 0.03]}
  - {id: box-cutter-1, category: box cutter, position: [0.15, 0.15, 0.01]}
  - {id: jar-1, category: jar, contents: screws, position: [0.25, 0.55, 0.06]}
  - {id: can-1, category: can, brand: wd-40, contents: lubricant, position: [0.38, 0.45, 0.10]}
  - {id: duct-tape-1, category: duct tape, position: [0.42, 0.25, 0.03]}
  - {id: glasses-1, category: safety glasses, position: [0.55, 0.35, 0.02]}
  - {id: bottle-1, category: bottle, brand: gatorade, contents: sports drink, position: [0.58, 0.60, 0.11]}
