name: g11a-workshop-bench
batch: "grounding-r11a"
description: >
  A workshop bench with a claw hammer, a Phillips screwdriver and a flathead
  screwdriver, an adjustable wrench, a DeWalt cordless drill, a tape measure,
  a utility knife, a small box of wood screws, a tube of Gorilla Glue, a
  pencil, a sheet of sandpaper, and a can of WD-40.
requests:
  - text: "I've got to cut this plank in half. What can I use?"
    kind: use
    targets: []
    why: There is no saw on the bench; a utility knife cannot cut through a plank.
  - text: "This door hinge squeaks like crazy."
    kind: need
    targets: [can-1]
  - text: "Toss me a screwdriver."
    kind: category
    targets: [screwdriver-1, screwdriver-2]
  - text: "Where's the DeWalt gone?"
    kind: brand
    targets: [drill-1]
  - text: "Hand me the hammer or the wrench, doesn't matter which."
    kind: alternative
    targets: [hammer-1, wrench-1]
  - text: "Anything here that runs on a battery?"
    kind: property
    targets: [drill-1]
  - text: "A screwdriver, but not the Phillips."
    kind: negation
    targets: [screwdriver-2]
  - text: "I want to join these two boards, but without putting a screw through them."
    kind: combined
    targets: [tube-1]
objects:
  - id: hammer-1
    category: hammer
    kind: "claw"
    position: [-0.50, 0.30, 0.02]
  - id: screwdriver-1
    category: screwdriver
    kind: "phillips"
    position: [-0.30, 0.20, 0.01]
  - id: screwdriver-2
    category: screwdriver
    kind: "flathead"
    position: [-0.25, 0.22, 0.01]
  - id: wrench-1
    category: wrench
    kind: "adjustable"
    position: [-0.10, 0.30, 0.01]
  - id: drill-1
    category: drill
    brand: "dewalt"
    kind: "cordless"
    position: [0.10, 0.50, 0.10]
  - id: tape-measure-1
    category: tape measure
    position: [0.25, 0.20, 0.03]
  - id: utility-knife-1
    category: utility knife
    position: [0.35, 0.25, 0.01]
  - id: box-1
    category: box
    contents: "wood screws"
    size: 1
    position: [0.45, 0.45, 0.03]
  - id: tube-1
    category: tube
    brand: "gorilla glue"
    contents: "glue"
    position: [0.05, 0.20, 0.02]
  - id: pencil-1
    category: pencil
    position: [0.20, 0.35, 0.01]
  - id: sandpaper-1
    category: sandpaper
    position: [-0.40, 0.55, 0.00]
  - id: can-1
    category: spray can
    brand: "wd-40"
    contents: "lubricant"
    position: [0.55, 0.60, 0.10]
