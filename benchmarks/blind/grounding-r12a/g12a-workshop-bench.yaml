name: g12a-workshop-bench
batch: "grounding-r12a"
description: >
  A workshop bench: a claw hammer, a Phillips screwdriver with a red handle, a
  flathead screwdriver with a yellow handle, needle-nose pliers, a Stanley tape
  measure, a spray can of WD-40, a glass jar of screws, a cardboard box of
  nails, leather work gloves, safety glasses, a yellow DeWalt cordless drill,
  a sheet of sandpaper, an oily rag and a thermos of coffee.
requests:
  - text: "pass me a screwdriver"
    kind: category
    targets: [screwdriver-1, screwdriver-2]
  - text: "where's the DeWalt got to? bring it here"
    kind: brand
    targets: [drill-1]
  - text: "I need something to knock this nail in with"
    kind: use
    targets: [hammer-1]
  - text: "this gate hinge won't stop squeaking"
    kind: need
    targets: [wd40-1]
  - text: "the screwdriver that isn't the Phillips"
    kind: negation
    targets: [screwdriver-2]
  - text: "the thing I was just wiping my hands on, chuck it over"
    kind: reference
    targets: [rag-1]
    why: The oily rag is the only thing on the bench used for wiping hands.
  - text: "pliers or a wrench, whichever's closer"
    kind: alternative
    targets: [pliers-1]
    why: There is no wrench, so only the pliers fit.
  - text: "got a hacksaw there?"
    kind: category
    targets: []
    why: There is no saw of any kind on the bench.
objects:
  - id: hammer-1
    category: hammer
    kind: claw
    position: [-0.55, 0.30, 0.02]
  - id: screwdriver-1
    category: screwdriver
    kind: phillips
    color: red
    position: [-0.40, 0.20, 0.015]
  - id: screwdriver-2
    category: screwdriver
    kind: flathead
    color: yellow
    position: [-0.35, 0.22, 0.015]
  - id: pliers-1
    category: pliers
    kind: needle-nose
    position: [-0.25, 0.18, 0.01]
  - id: tape-measure-1
    category: tape measure
    brand: stanley
    position: [-0.10, 0.15, 0.03]
  - id: wd40-1
    category: spray can
    brand: wd-40
    contents: lubricant
    position: [0.05, 0.55, 0.10]
  - id: jar-1
    category: jar
    contents: screws
    material: glass
    position: [0.15, 0.60, 0.06]
  - id: box-1
    category: box
    contents: nails
    material: cardboard
    position: [0.25, 0.60, 0.03]
  - id: gloves-1
    category: gloves
    material: leather
    position: [0.40, 0.30, 0.02]
  - id: glasses-1
    category: safety glasses
    position: [0.45, 0.45, 0.02]
  - id: drill-1
    category: drill
    brand: dewalt
    color: yellow
    kind: cordless
    position: [0.20, 0.35, 0.08]
  - id: sandpaper-1
    category: sandpaper
    position: [-0.10, 0.40, 0.002]
  - id: rag-1
    category: rag
    state: oily
    position: [0.55, 0.20, 0.01]
  - id: thermos-1
    category: thermos
    contents: coffee
    position: [0.55, 0.60, 0.12]
