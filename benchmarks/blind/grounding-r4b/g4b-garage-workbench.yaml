name: g4b-garage-workbench
batch: "grounding-r4b"
description: >
  A garage workbench. There is a claw hammer, a yellow flathead screwdriver, a
  red Phillips screwdriver, an adjustable wrench, a pair of pliers, a Stanley
  tape measure, a can of WD-40, a roll of silver duct tape, a small box of wood
  screws, a pair of work gloves, a utility knife, a dirty rag, a pair of safety
  glasses, and an open can of Coca-Cola.
requests:
  - text: "Hand me a screwdriver."
    kind: category
    targets: [screwdriver-1, screwdriver-2]
  - text: "Toss me the WD-40."
    kind: brand
    targets: [can-1]
  - text: "Got something I can get this rusted bolt loose with?"
    kind: use
    targets: [wrench-1, pliers-1, can-1]
    why: "The wrench or pliers can turn it; penetrating spray helps free it."
  - text: "That door hinge has been squeaking for weeks and it's driving me nuts."
    kind: need
    targets: [can-1]
    why: "WD-40 is the lubricant."
  - text: "The screwdriver that isn't the Phillips."
    kind: negation
    targets: [screwdriver-1]
  - text: "Anything sharp on there?"
    kind: property
    targets: [knife-1]
    why: "The utility knife is the only bladed tool."
  - text: "That Coke I cracked open earlier, pass it here."
    kind: reference
    targets: [can-2]
  - text: "I need to measure this board, but not with the Stanley, its tape is snapped."
    kind: combined
    targets: []
    why: "The Stanley tape measure is the only measuring tool on the bench."
objects:
  - id: hammer-1
    category: hammer
    kind: claw
    position: [-0.50, 0.30, 0.02]
  - id: screwdriver-1
    category: screwdriver
    kind: flathead
    color: yellow
    position: [-0.30, 0.15, 0.01]
  - id: screwdriver-2
    category: screwdriver
    kind: phillips
    color: red
    position: [-0.25, 0.18, 0.01]
  - id: wrench-1
    category: wrench
    kind: adjustable
    position: [-0.10, 0.20, 0.01]
  - id: pliers-1
    category: pliers
    position: [0.00, 0.15, 0.01]
  - id: tape-1
    category: tape measure
    brand: stanley
    position: [0.15, 0.25, 0.03]
  - id: can-1
    category: can
    contents: lubricant
    brand: wd-40
    position: [0.30, 0.50, 0.10]
  - id: tape-2
    category: duct tape
    color: silver
    position: [0.45, 0.40, 0.03]
  - id: box-1
    category: box
    contents: screws
    position: [0.10, 0.45, 0.02]
  - id: gloves-1
    category: work gloves
    position: [-0.40, 0.55, 0.01]
  - id: knife-1
    category: utility knife
    position: [0.25, 0.10, 0.01]
  - id: rag-1
    category: rag
    state: dirty
    position: [0.50, 0.15, 0.01]
  - id: glasses-1
    category: safety glasses
    position: [-0.15, 0.50, 0.02]
  - id: can-2
    category: can
    contents: cola
    brand: coca-cola
    state: open
    position: [0.55, 0.60, 0.06]
