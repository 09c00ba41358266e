name: g5b-garage-workbench
batch: "grounding-r5b"
description: >
  A garage workbench with a claw hammer, a Phillips screwdriver, a flathead
  screwdriver with a yellow handle, a DeWalt cordless drill, a tape measure,
  a can of WD-40, a box cutter, a roll of duct tape, a jar of assorted
  screws, a pair of work gloves, an old rag, and a can of Monster energy
  drink.
requests:
  - text: "Hand me the screwdriver with the yellow handle."
    kind: combined
    targets: [screwdriver-2]
  - text: "Where'd the WD-40 go? Throw it over."
    kind: brand
    targets: [can-1]
  - text: "Anything soft on there?"
    kind: property
    targets: [rag-1, gloves-1]
  - text: "The door hinge squeals every single time I open it."
    kind: need
    targets: [can-1]
    why: "WD-40 is the lubricant that stops a squeak."
  - text: "Screwdriver, not the flathead."
    kind: negation
    targets: [screwdriver-1]
  - text: "I dumped those screws in something earlier, bring it here."
    kind: reference
    targets: [jar-1]
  - text: "What can I slice this cardboard box open with?"
    kind: use
    targets: [cutter-1]
  - text: "A wrench or a socket set, whichever you can find."
    kind: alternative
    targets: []
    why: "There is no wrench or socket set on the bench."
objects:
  - id: hammer-1
    category: hammer
    kind: claw
    position: [-0.40, 0.30, 0.02]
  - id: screwdriver-1
    category: screwdriver
    kind: phillips
    position: [-0.25, 0.20, 0.015]
  - id: screwdriver-2
    category: screwdriver
    kind: flathead
    color: yellow
    position: [-0.18, 0.22, 0.015]
  - id: drill-1
    category: drill
    brand: dewalt
    kind: cordless
    position: [0.30, 0.45, 0.10]
  - id: tape-measure-1
    category: tape measure
    position: [0.05, 0.20, 0.03]
  - id: can-1
    category: spray can
    contents: lubricant
    brand: wd-40
    position: [0.15, 0.55, 0.10]
  - id: cutter-1
    category: box cutter
    position: [0.20, 0.15, 0.01]
  - id: tape-1
    category: duct tape
    position: [0.40, 0.20, 0.03]
  - id: jar-1
    category: jar
    contents: screws
    position: [-0.05, 0.50, 0.06]
  - id: gloves-1
    category: gloves
    kind: work
    position: [-0.35, 0.55, 0.02]
  - id: rag-1
    category: rag
    state: old
    position: [0.45, 0.40, 0.01]
  - id: can-2
    category: can
    contents: energy drink
    brand: monster
    position: [0.00, 0.65, 0.08]
