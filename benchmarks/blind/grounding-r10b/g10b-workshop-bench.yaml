name: g10b-workshop-bench
batch: "grounding-r10b"
description: >
  A workshop bench with a wooden-handled hammer, a red Phillips screwdriver
  and a yellow flathead screwdriver, an adjustable wrench, a yellow Stanley
  tape measure, a yellow DeWalt drill, a glass jar of screws and a glass jar
  of nails, a can of WD-40, a pair of leather work gloves, a carpenter's
  pencil, a thermos of coffee and an oily rag.
requests:
  - text: "I need something to drive these nails in."
    kind: use
    targets: [hammer-1]
  - text: "Grab me the DeWalt, would you?"
    kind: brand
    targets: [drill-1]
  - text: "Screwdriver please — not the flathead."
    kind: negation
    targets: [screwdriver-1]
  - text: "Pass me anything yellow."
    kind: property
    targets: [screwdriver-2, tape-1, drill-1]
  - text: "This door hinge squeaks like crazy."
    kind: need
    targets: [can-1]
    why: WD-40 is the lubricant on the bench.
  - text: "Is there a saw on the bench?"
    kind: category
    targets: []
    why: there is no saw.
  - text: "Something yellow to take a measurement with."
    kind: combined
    targets: [tape-1]
  - text: "I dropped one of the screws — hand me the jar it came out of."
    kind: reference
    targets: [jar-1]
objects:
  - id: hammer-1
    category: hammer
    handle: wood
    position: [-0.50, 0.25, 0.02]
  - id: screwdriver-1
    category: screwdriver
    kind: phillips
    color: red
    position: [-0.30, 0.15, 0.015]
  - id: screwdriver-2
    category: screwdriver
    kind: flathead
    color: yellow
    position: [-0.25, 0.18, 0.015]
  - id: wrench-1
    category: wrench
    kind: adjustable
    position: [-0.10, 0.20, 0.01]
  - id: tape-1
    category: tape measure
    brand: stanley
    color: yellow
    position: [0.05, 0.15, 0.03]
  - id: drill-1
    category: drill
    brand: dewalt
    color: yellow
    position: [0.25, 0.40, 0.10]
  - id: jar-1
    category: jar
    contents: screws
    material: glass
    position: [0.40, 0.50, 0.06]
  - id: jar-2
    category: jar
    contents: nails
    material: glass
    position: [0.50, 0.50, 0.06]
  - id: can-1
    category: can
    brand: "wd-40"
    position: [0.55, 0.30, 0.10]
  - id: gloves-1
    category: gloves
    material: leather
    position: [0.15, 0.05, 0.02]
  - id: pencil-1
    category: pencil
    kind: carpenter's pencil
    position: [0.00, 0.05, 0.005]
  - id: thermos-1
    category: thermos
    contents: coffee
    position: [-0.55, 0.55, 0.13]
  - id: rag-1
    category: rag
    state: oily
    position: [0.35, 0.10, 0.01]
