name: g9b-workshop-bench
batch: "grounding-r9b"
description: >
  A workshop bench. A claw hammer and a rubber mallet lie at the front. There
  is a Phillips screwdriver with a yellow handle and a flathead screwdriver with
  a red handle, a Stanley utility knife, and a DeWalt cordless drill. A small
  metal tin holds loose wood screws. A can of WD-40, a tape measure, a pencil,
  and a dirty rag are toward the back, plus a thermos of coffee.
requests:
  - text: I need a screwdriver
    kind: category
    targets: [screwdriver-1, screwdriver-2]
  - text: where's the DeWalt
    kind: brand
    targets: [drill-1]
  - text: this hinge squeaks like crazy
    kind: need
    targets: [can-1]
  - text: something I can slice through this cardboard with
    kind: use
    targets: [knife-1]
  - text: the hammer, not the rubber one
    kind: negation
    targets: [hammer-1]
  - text: either screwdriver, the yellow or the red one
    kind: alternative
    targets: [screwdriver-1, screwdriver-2]
  - text: I need to see if this board is long enough
    kind: need
    targets: [tape-1]
  - text: the red-handled one for slotted screws
    kind: combined
    targets: [screwdriver-2]
objects:
  - {id: hammer-1, category: hammer, kind: claw hammer, position: [-0.30, 0.10, 0.02]}
  - {id: mallet-1, category: mallet, material: rubber, position: [-0.15, 0.10, 0.03]}
  - {id: screwdriver-1, category: screwdriver, kind: phillips, color: yellow, position: [0.00, 0.15, 0.02]}
  - {id: screwdriver-2, category: screwdriver, kind: flathead, color: red, position: [0.08, 0.15, 0.02]}
  - {id: knife-1, category: utility knife, brand: stanley, position: [0.20, 0.12, 0.01]}
  - {id: drill-1, category: drill, brand: dewalt, kind: cordless, position: [0.40, 0.25, 0.10]}
  - {id: tin-1, category: tin, material: metal, position: [-0.40, 0.35, 0.03]}
  - {id: screws-1, category: screws, kind: wood screws, in: tin-1, position: [-0.40, 0.35, 0.03]}
  - {id: can-1, category: spray can, brand: wd-40, position: [-0.20, 0.45, 0.10]}
  - {id: tape-1, category: tape measure, position: [0.00, 0.45, 0.03]}
  - {id: pencil-1, category: pencil, position: [0.10, 0.40, 0.01]}
  - {id: rag-1, category: rag, state: dirty, position: [0.25, 0.50, 0.01]}
  - {id: thermos-1, category: thermos, contents: coffee, position: [0.45, 0.55, 0.12]}
