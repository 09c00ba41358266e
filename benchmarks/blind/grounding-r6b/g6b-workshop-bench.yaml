name: g6b-workshop-bench
batch: "grounding-r6b"
description: >
  On the workshop bench: a claw hammer, a Phillips screwdriver with a red
  handle, a flathead screwdriver with a yellow handle, a DeWalt cordless drill,
  a Stanley tape measure, a box of wood screws, a jar of nails, a wood chisel,
  a utility knife, a sheet of sandpaper, a can of WD-40 and a carpenter's
  pencil.
requests:
  - text: "Something I can bang these nails in with."
    kind: use
    targets: [hammer-1]
  - text: "Chuck me the Stanley."
    kind: brand
    targets: [tape-1]
  - text: "I need a screwdriver, just not the Phillips."
    kind: negation
    targets: [screwdriver-2]
  - text: "This gate hinge squeaks every time anyone walks through."
    kind: need
    targets: [can-1]
  - text: "Another sharp tool, please. Not the utility knife."
    kind: combined
    targets: [chisel-1]
    why: Apart from the utility knife, only the chisel has a cutting edge.
  - text: "Anything here that runs on a battery?"
    kind: property
    targets: [drill-1]
  - text: "A screw or a nail, whichever's handier."
    kind: alternative
    targets: [box-1, jar-1]
  - text: "Give me back the thing I was just measuring the shelf with."
    kind: reference
    targets: [tape-1]
objects:
  - id: hammer-1
    category: hammer
    kind: claw
    position: [-0.45, 0.20, 0.02]
  - id: screwdriver-1
    category: screwdriver
    kind: phillips
    handle_color: red
    position: [-0.30, 0.10, 0.01]
  - id: screwdriver-2
    category: screwdriver
    kind: flathead
    handle_color: yellow
    position: [-0.25, 0.12, 0.01]
  - id: drill-1
    category: drill
    brand: dewalt
    kind: cordless
    position: [-0.05, 0.40, 0.10]
  - id: tape-1
    category: tape measure
    brand: stanley
    position: [0.10, 0.15, 0.03]
  - id: box-1
    category: box
    contents: wood screws
    position: [0.22, 0.35, 0.03]
  - id: jar-1
    category: jar
    contents: nails
    position: [0.32, 0.38, 0.06]
  - id: chisel-1
    category: chisel
    position: [0.20, 0.08, 0.01]
  - id: knife-1
    category: utility knife
    position: [0.30, 0.10, 0.01]
  - id: sandpaper-1
    category: sandpaper
    position: [0.42, 0.20, 0.00]
  - id: can-1
    category: can
    brand: wd-40
    contents: lubricant
    position: [0.50, 0.42, 0.10]
  - id: pencil-1
    category: pencil
    kind: carpenter's
    position: [0.00, 0.05, 0.01]
