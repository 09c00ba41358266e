name: g13b-workshop-bench
batch: "grounding-r13b"
description: >
  A workshop bench holds a claw hammer, a Phillips screwdriver, a flathead
  screwdriver, a DeWalt cordless drill, a Stanley tape measure that was just
  used and is still lying open, a can of WD-40, a pair of pliers, a plastic
  tub of assorted screws, a box cutter, a roll of duct tape, and a pair of
  work gloves.
requests:
  - text: "Gotta drive this nail into the stud."
    kind: use
    targets: [hammer-1]
  - text: "Hand me something sharp."
    kind: property
    targets: [cutter-1]
  - text: "Where is the DeWalt? Bring it over."
    kind: brand
    targets: [drill-1]
  - text: "A screwdriver, not the Phillips."
    kind: negation
    targets: [screwdriver-2]
  - text: "Pliers or a wrench, whichever's closer."
    kind: alternative
    targets: [pliers-1]
    why: "There is no wrench; the pliers fit."
  - text: "The thing I was measuring with a second ago, pass it back."
    kind: reference
    targets: [tape-measure-1]
  - text: "Something to drive screws with that doesn't need a battery."
    kind: combined
    targets: [screwdriver-1, screwdriver-2]
    why: "The drill is cordless and battery-powered; both hand screwdrivers fit."
  - text: "Is there a level anywhere on here?"
    kind: category
    targets: []
    why: "No level on the bench."
objects:
  - id: hammer-1
    category: hammer
    kind: claw hammer
    position: [-0.50, 0.20, 0.02]
  - id: screwdriver-1
    category: screwdriver
    kind: phillips
    position: [-0.38, 0.15, 0.01]
  - id: screwdriver-2
    category: screwdriver
    kind: flathead
    position: [-0.30, 0.16, 0.01]
  - id: drill-1
    category: drill
    brand: dewalt
    kind: cordless
    position: [-0.10, 0.40, 0.10]
  - id: tape-measure-1
    category: tape measure
    brand: stanley
    state: open
    position: [0.05, 0.12, 0.03]
  - id: can-1
    category: can
    brand: wd-40
    contents: lubricant
    position: [0.20, 0.45, 0.10]
  - id: pliers-1
    category: pliers
    position: [0.15, 0.20, 0.01]
  - id: tub-1
    category: tub
    material: plastic
    contents: screws
    position: [0.35, 0.35, 0.04]
  - id: cutter-1
    category: box cutter
    position: [0.30, 0.10, 0.01]
  - id: tape-1
    category: tape
    kind: duct tape
    position: [0.45, 0.20, 0.03]
  - id: gloves-1
    category: gloves
    kind: work gloves
    position: [0.55, 0.40, 0.02]
