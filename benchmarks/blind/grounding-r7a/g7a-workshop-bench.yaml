name: g7a-workshop-bench
batch: "grounding-r7a"
description: >
  A workshop bench. There is a claw hammer, a Phillips screwdriver with a red
  handle, a flathead screwdriver with a yellow handle, a Stanley tape measure,
  a small cardboard box of wood screws, a yellow DeWalt cordless drill, a pair
  of safety glasses, a pair of leather work gloves, a can of WD-40, a utility
  knife, an oily rag and a thermos of coffee.
requests:
  - kind: category
    text: hand me a screwdriver
    targets: [screwdriver-1, screwdriver-2]
  - kind: brand
    text: where'd the DeWalt go? bring it here
    targets: [drill-1]
  - kind: use
    text: this hinge is rusted stiff, got something to loosen it up?
    targets: [can-1]
  - kind: need
    text: these splinters are tearing my hands up
    targets: [gloves-1]
  - kind: negation
    text: screwdriver please, not the Phillips
    targets: [screwdriver-2]
  - kind: alternative
    text: either the hammer or the mallet, don't care which
    targets: [hammer-1]
    why: There is no mallet; the claw hammer fits.
  - kind: property
    text: I need something with a blade on it
    targets: [knife-1]
  - kind: combined
    text: a cordless power tool that isn't yellow
    targets: []
    why: The only power tool is the drill, and it is yellow.
objects:
  - id: hammer-1
    category: hammer
    kind: claw hammer
    position: [-0.50, 0.30, 0.02]
  - id: screwdriver-1
    category: screwdriver
    kind: phillips
    color: red
    position: [-0.30, 0.20, 0.01]
  - id: screwdriver-2
    category: screwdriver
    kind: flathead
    color: yellow
    position: [-0.25, 0.25, 0.01]
  - id: tape-1
    category: tape measure
    brand: stanley
    position: [-0.05, 0.15, 0.03]
  - id: box-1
    category: box
    material: cardboard
    contents: wood screws
    position: [0.10, 0.40, 0.03]
  - id: drill-1
    category: drill
    brand: dewalt
    kind: cordless
    color: yellow
    position: [0.35, 0.45, 0.10]
  - id: glasses-1
    category: safety glasses
    position: [0.50, 0.20, 0.02]
  - id: gloves-1
    category: work gloves
    material: leather
    position: [0.55, 0.35, 0.02]
  - id: can-1
    category: can
    brand: wd-40
    contents: lubricant
    position: [-0.10, 0.60, 0.09]
  - id: knife-1
    category: utility knife
    position: [0.20, 0.15, 0.01]
  - id: rag-1
    category: rag
    state: oily
    position: [0.05, 0.60, 0.01]
  - id: thermos-1
    category: thermos
    contents: coffee
    position: [-0.45, 0.60, 0.13]
