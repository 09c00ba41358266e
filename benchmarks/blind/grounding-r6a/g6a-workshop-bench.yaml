name: g6a-workshop-bench
batch: "grounding-r6a"
description: >
  A workshop bench with a claw hammer, a red Phillips screwdriver and a yellow
  flathead screwdriver, a Stanley tape measure, an adjustable wrench, a small
  cardboard box of nails, a glass jar of screws, a pair of safety glasses,
  work gloves, a can of WD-40, an oily rag, a yellow DeWalt cordless drill and
  a utility knife.
requests:
  - text: I've got a few nails to knock into this frame. What do I use?
    kind: use
    targets: [hammer-1]
  - text: Grab the DeWalt for me.
    kind: brand
    targets: [drill-1]
  - text: This hinge squeaks every single time I open it.
    kind: need
    targets: [can-1]
    why: WD-40 is the lubricant on the bench.
  - text: The screwdriver that isn't for Phillips screws.
    kind: combined
    targets: [screwdriver-2]
  - text: Anything with a blade?
    kind: property
    targets: [knife-1]
  - text: I'm about to cut sheet metal and I don't want bits flying into my eyes.
    kind: need
    targets: [glasses-1]
  - text: That rag is disgusting, give it here so I can bin it.
    kind: reference
    targets: [rag-1]
  - text: Pass me some fasteners.
    kind: category
    targets: [box-1, jar-1]
    why: The nails and the screws are both fasteners.
objects:
  - id: hammer-1
    category: hammer
    kind: claw hammer
    position: [-0.5, 0.3, 0.02]
  - id: screwdriver-1
    category: screwdriver
    kind: phillips
    color: red
    position: [-0.35, 0.2, 0.015]
  - id: screwdriver-2
    category: screwdriver
    kind: flathead
    color: yellow
    position: [-0.3, 0.24, 0.015]
  - id: tape-1
    category: tape measure
    brand: stanley
    position: [-0.15, 0.4, 0.03]
  - id: wrench-1
    category: wrench
    kind: adjustable
    position: [0.0, 0.2, 0.01]
  - id: box-1
    category: box
    material: cardboard
    contents: nails
    position: [0.1, 0.45, 0.03]
  - id: jar-1
    category: jar
    material: glass
    contents: screws
    position: [0.2, 0.5, 0.05]
  - id: glasses-1
    category: safety glasses
    position: [0.3, 0.15, 0.02]
  - id: gloves-1
    category: gloves
    kind: work gloves
    position: [0.4, 0.3, 0.02]
  - id: can-1
    category: can
    brand: wd-40
    position: [0.5, 0.5, 0.1]
  - id: rag-1
    category: rag
    state: oily
    position: [0.55, 0.2, 0.01]
  - id: drill-1
    category: drill
    brand: dewalt
    color: yellow
    position: [-0.1, 0.55, 0.1]
  - id: knife-1
    category: utility knife
    position: [0.15, 0.2, 0.01]
