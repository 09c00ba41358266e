name: g12b-workshop-bench
batch: "grounding-r12b"
description: >
  A workshop bench. Laid out along the front are a claw hammer, a Phillips
  screwdriver, a flathead screwdriver, a tape measure and a box cutter. Behind
  them stand a yellow DeWalt cordless drill, a glass jar of assorted screws, a
  can of WD-40, a pair of safety glasses, a roll of duct tape and a thermos of
  coffee.
requests:
  - text: I need something I can drive a nail in with
    kind: use
    targets: [hammer-1]
  - text: grab me a screwdriver
    kind: category
    targets: [screwdriver-1, screwdriver-2]
  - text: a screwdriver - not the flathead though
    kind: negation
    targets: [screwdriver-1]
  - text: this door hinge squeaks like crazy
    kind: need
    targets: [can-1]
  - text: hand me the DeWalt
    kind: brand
    targets: [drill-1]
  - text: those screws I was sorting earlier, pass me the whole jar
    kind: reference
    targets: [jar-1]
  - text: the hammer or the drill, whichever, I just need to get this in
    kind: alternative
    targets: [hammer-1, drill-1]
  - text: is there a spirit level around here?
    kind: category
    targets: []
    why: there is no level on the bench
objects:
  - {id: hammer-1, category: hammer, type: claw hammer, position: [-0.50, 0.15, 0.02]}
  - {id: screwdriver-1, category: screwdriver, type: phillips, position: [-0.30, 0.14, 0.01]}
  - {id: screwdriver-2, category: screwdriver, type: flathead, position: [-0.18, 0.15, 0.01]}
  - {id: tape-measure-1, category: tape measure, position: [0.05, 0.14, 0.03]}
  - {id: cutter-1, category: box cutter, position: [0.22, 0.13, 0.01]}
  - {id: drill-1, category: drill, brand: dewalt, color: yellow, type: cordless, position: [-0.45, 0.45, 0.12]}
  - {id: jar-1, category: jar, contents: screws, material: glass, position: [-0.20, 0.48, 0.07]}
  - {id: can-1, category: spray can, brand: wd-40, contents: lubricant, position: [0.00, 0.50, 0.10]}
  - {id: glasses-1, category: safety glasses, position: [0.20, 0.42, 0.02]}
  - {id: tape-1, category: duct tape, position: [0.38, 0.45, 0.03]}
  - {id: thermos-1, category: thermos, contents: coffee, position: [0.55, 0.50, 0.13]}
