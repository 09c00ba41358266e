name: g14a-workshop-bench
batch: "grounding-r14a"
description: >
  On the workshop bench: a claw hammer, a red-handled Phillips screwdriver, a
  yellow-handled flathead screwdriver, a DeWalt cordless drill and a Stanley
  tape measure. There is an open box of nails, a glass jar of screws, a utility
  knife, a pair of safety glasses, a can of WD-40 and a sheet of sandpaper. A
  thermos of coffee stands at the back corner.
requests:
  - text: "Give me something to knock these nails in with."
    kind: use
    targets: [hammer-1]
  - text: "Where's the DeWalt? Bring it over."
    kind: brand
    targets: [drill-1]
  - text: "This hinge squeaks like crazy."
    kind: need
    targets: [can-1]
  - text: "Screwdriver, not the Phillips."
    kind: negation
    targets: [screwdriver-2]
  - text: "I need something with a sharp blade."
    kind: property
    targets: [knife-1]
  - text: "The Phillips with the yellow handle"
    kind: combined
    targets: []
    why: the Phillips has a red handle; the yellow-handled one is a flathead
  - text: "Hand me some fasteners."
    kind: category
    targets: [box-1, jar-1]
  - text: "Pass me what I poured my coffee into this morning."
    kind: reference
    targets: [thermos-1]
objects:
  - id: hammer-1
    category: hammer
    kind: claw
    position: [-0.45, 0.20, 0.02]
  - id: screwdriver-1
    category: screwdriver
    kind: phillips
    color: red
    position: [-0.33, 0.15, 0.01]
  - id: screwdriver-2
    category: screwdriver
    kind: flathead
    color: yellow
    position: [-0.28, 0.18, 0.01]
  - id: drill-1
    category: drill
    brand: dewalt
    kind: cordless
    position: [-0.10, 0.40, 0.10]
  - id: tape-1
    category: tape measure
    brand: stanley
    position: [0.05, 0.20, 0.03]
  - id: box-1
    category: box
    contents: nails
    state: open
    position: [0.15, 0.35, 0.03]
  - id: jar-1
    category: jar
    contents: screws
    material: glass
    position: [0.25, 0.40, 0.06]
  - id: knife-1
    category: utility knife
    position: [0.20, 0.12, 0.01]
  - id: glasses-1
    category: safety glasses
    position: [0.35, 0.20, 0.02]
  - id: can-1
    category: can
    brand: wd-40
    contents: lubricant
    position: [0.42, 0.35, 0.10]
  - id: sandpaper-1
    category: sandpaper
    position: [0.00, 0.10, 0.00]
  - id: thermos-1
    category: thermos
    contents: coffee
    position: [0.48, 0.60, 0.14]
