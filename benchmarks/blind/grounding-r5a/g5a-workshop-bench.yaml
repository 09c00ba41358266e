name: g5a-workshop-bench
batch: "grounding-r5a"
description: >
  The workshop bench has a claw hammer, a red-handled Phillips screwdriver, a
  yellow-handled flathead screwdriver, a DeWalt cordless drill, a Stanley tape
  measure, a box cutter, a glass jar of nails, a roll of silver duct tape, a
  pair of work gloves, a can of WD-40, and a carpenter's pencil.
requests:
  - text: "Hand me something to knock these nails in with."
    kind: use
    targets: [hammer-1]
  - text: "Where's the WD-40?"
    kind: brand
    targets: [can-1]
  - text: "This hinge squeaks like crazy every time I open it."
    kind: need
    targets: [can-1]
  - text: "Screwdriver please, but not the Phillips."
    kind: negation
    targets: [screwdriver-2]
  - text: "I need a screwdriver."
    kind: category
    targets: [screwdriver-1, screwdriver-2]
  - text: "The tape measure or a pencil, whichever's closer to you."
    kind: alternative
    targets: [tape-1, pencil-1]
  - text: "The red-handled screwdriver, please."
    kind: combined
    targets: [screwdriver-1]
  - text: "I just topped up the nails in it, pass that jar back."
    kind: reference
    targets: [jar-1]
objects:
  - id: hammer-1
    category: hammer
    kind: claw hammer
    position: [-0.50, 0.30, 0.02]
  - id: screwdriver-1
    category: screwdriver
    kind: phillips
    color: red
    position: [-0.35, 0.20, 0.015]
  - id: screwdriver-2
    category: screwdriver
    kind: flathead
    color: yellow
    position: [-0.30, 0.24, 0.015]
  - id: drill-1
    category: drill
    brand: dewalt
    kind: cordless
    position: [0.00, 0.50, 0.10]
  - id: tape-1
    category: tape measure
    brand: stanley
    position: [0.20, 0.25, 0.04]
  - id: cutter-1
    category: box cutter
    position: [0.28, 0.18, 0.01]
  - id: jar-1
    category: jar
    contents: nails
    material: glass
    position: [-0.15, 0.55, 0.07]
  - id: tape-2
    category: duct tape
    color: silver
    position: [0.40, 0.45, 0.03]
  - id: gloves-1
    category: work gloves
    position: [0.50, 0.30, 0.02]
  - id: can-1
    category: spray can
    brand: wd-40
    contents: lubricant
    position: [0.12, 0.60, 0.10]
  - id: pencil-1
    category: pencil
    kind: carpenter's pencil
    position: [0.05, 0.15, 0.01]
