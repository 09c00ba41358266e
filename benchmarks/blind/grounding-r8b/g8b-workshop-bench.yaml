name: g8b-workshop-bench
batch: "grounding-r8b"
description: >
  A workshop bench with a wooden-handled hammer, a red Phillips screwdriver and
  a yellow flathead screwdriver, an adjustable wrench, a Stanley tape measure,
  a jar of screws and a jar of nails, a bottle of Titebond wood glue, a can of
  WD-40, a sheet of sandpaper, a carpenter's pencil, a box cutter and a dust
  mask.
requests:
  - text: "Hand me a screwdriver."
    kind: category
    targets: [screwdriver-1, screwdriver-2]
  - text: "WD-40, please, this hinge won't stop squeaking."
    kind: brand
    targets: [can-1]
  - text: "This nut's seized and my fingers can't budge it."
    kind: need
    targets: [wrench-1]
  - text: "Got anything I can smooth this rough edge with?"
    kind: use
    targets: [sandpaper-1]
  - text: "Not the Phillips, the other screwdriver."
    kind: negation
    targets: [screwdriver-2]
  - text: "Either jar, the screws or the nails."
    kind: alternative
    targets: [jar-1, jar-2]
  - text: "Anything with a blade on it?"
    kind: property
    targets: [cutter-1]
  - text: "The tool with the wooden handle, the one you bang nails in with."
    kind: combined
    targets: [hammer-1]
objects:
  - id: hammer-1
    category: hammer
    handle: wood
    position: [-0.50, 0.20, 0.02]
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
    position: [-0.10, 0.12, 0.01]
  - id: tape-1
    category: tape measure
    brand: stanley
    position: [0.05, 0.30, 0.03]
  - id: jar-1
    category: jar
    contents: screws
    position: [0.20, 0.50, 0.06]
  - id: jar-2
    category: jar
    contents: nails
    position: [0.28, 0.50, 0.06]
  - id: glue-1
    category: bottle
    brand: titebond
    contents: wood glue
    position: [0.40, 0.45, 0.08]
  - id: can-1
    category: can
    brand: wd-40
    position: [0.48, 0.40, 0.10]
  - id: sandpaper-1
    category: sandpaper
    position: [0.10, 0.10, 0.002]
  - id: pencil-1
    category: pencil
    kind: carpenter's pencil
    position: [0.25, 0.10, 0.005]
  - id: cutter-1
    category: box cutter
    position: [0.35, 0.15, 0.01]
  - id: mask-1
    category: dust mask
    position: [-0.45, 0.45, 0.03]
