name: g7b-workshop-bench
batch: "grounding-r7b"
description: >
  A workshop bench. There is a hammer with a wooden handle, a red Phillips
  screwdriver and a yellow flathead screwdriver, an adjustable wrench and a
  yellow Stanley tape measure. A small cardboard box of wood screws sits next to
  a bottle of Titebond wood glue. There is also a yellow Stanley utility knife,
  a pair of work gloves, a can of WD-40, a thermos of coffee, an oily rag and a
  few sheets of sandpaper.
requests:
  - text: "Hand me a screwdriver."
    kind: category
    targets: [screwdriver-1, screwdriver-2]
  - text: "Where'd I put the WD-40?"
    kind: brand
    targets: [can-1]
  - text: "I need something to tighten this nut."
    kind: use
    targets: [wrench-1]
  - text: "Not the Phillips, the other screwdriver."
    kind: negation
    targets: [screwdriver-2]
  - text: "The thing I was measuring with a minute ago, toss it here."
    kind: reference
    targets: [tape-1]
  - text: "This hinge squeaks every single time I open the door."
    kind: need
    targets: [can-1]
    why: "WD-40 is the lubricant on the bench."
  - text: "A yellow tool that isn't for cutting."
    kind: combined
    targets: [tape-1, screwdriver-2]
    why: "The tape measure and the flathead are yellow; the yellow utility knife is for cutting."
  - text: "Bring me the glue or the screws, whichever's closer."
    kind: alternative
    targets: [bottle-1, box-1]
objects:
  - id: hammer-1
    category: hammer
    handle: wood
    position: [-0.50, 0.25, 0.02]
  - id: screwdriver-1
    category: screwdriver
    type: phillips
    color: red
    position: [-0.35, 0.20, 0.015]
  - id: screwdriver-2
    category: screwdriver
    type: flathead
    color: yellow
    position: [-0.30, 0.22, 0.015]
  - id: wrench-1
    category: wrench
    type: adjustable
    position: [-0.18, 0.20, 0.01]
  - id: tape-1
    category: tape measure
    brand: stanley
    color: yellow
    position: [-0.05, 0.18, 0.03]
  - id: box-1
    category: box
    contents: wood screws
    material: cardboard
    position: [0.08, 0.40, 0.03]
  - id: bottle-1
    category: bottle
    brand: titebond
    contents: wood glue
    position: [0.16, 0.42, 0.08]
  - id: knife-1
    category: utility knife
    brand: stanley
    color: yellow
    position: [0.10, 0.18, 0.01]
  - id: gloves-1
    category: work gloves
    position: [0.28, 0.25, 0.01]
  - id: can-1
    category: can
    brand: wd-40
    contents: lubricant spray
    position: [0.38, 0.45, 0.10]
  - id: thermos-1
    category: thermos
    contents: coffee
    position: [0.50, 0.40, 0.13]
  - id: rag-1
    category: rag
    state: oily
    position: [0.45, 0.15, 0.01]
  - id: sandpaper-1
    category: sandpaper
    position: [0.25, 0.50, 0.005]
