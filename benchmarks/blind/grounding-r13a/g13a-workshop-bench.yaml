name: g13a-workshop-bench
batch: "grounding-r13a"
description: >
  A workshop bench holding a claw hammer, a Phillips screwdriver and a
  flathead screwdriver, a yellow DeWalt cordless drill, a Stanley tape
  measure, an adjustable wrench, a can of WD-40, a jar of nails, a utility
  knife, a pair of safety glasses, a carpenter's pencil and a pair of leather
  work gloves.
requests:
  - text: "Pass me a screwdriver."
    kind: category
    targets: [screwdriver-1, screwdriver-2]
  - text: "Where's the DeWalt gotten to?"
    kind: brand
    targets: [drill-1]
  - text: "This bolt's rusted solid. What've we got that'll free it up?"
    kind: use
    targets: [can-1, wrench-1]
    why: "WD-40 loosens rust; the wrench turns the bolt"
  - text: "A screwdriver — the one that isn't the Phillips."
    kind: negation
    targets: [screwdriver-2]
  - text: "Anything on there that runs off a battery?"
    kind: property
    targets: [drill-1]
  - text: "I'd like something over my eyes before the chips start flying."
    kind: need
    targets: [glasses-1]
  - text: "Give me back what I was just banging those nails in with."
    kind: reference
    targets: [hammer-1]
  - text: "A hacksaw or any sort of saw — this pipe needs cutting."
    kind: alternative
    targets: []
    why: "there is no saw of any kind on the bench"
objects:
  - id: hammer-1
    category: hammer
    kind: claw
    position: [-0.5, 0.3, 0.02]
  - id: screwdriver-1
    category: screwdriver
    kind: phillips
    position: [-0.3, 0.22, 0.01]
  - id: screwdriver-2
    category: screwdriver
    kind: flathead
    position: [-0.25, 0.26, 0.01]
  - id: drill-1
    category: drill
    brand: dewalt
    kind: cordless
    color: yellow
    position: [0.0, 0.55, 0.1]
  - id: tape-1
    category: tape measure
    brand: stanley
    position: [0.2, 0.3, 0.03]
  - id: wrench-1
    category: wrench
    kind: adjustable
    position: [0.3, 0.2, 0.01]
  - id: can-1
    category: can
    brand: wd-40
    contents: lubricant spray
    position: [0.45, 0.6, 0.1]
  - id: jar-1
    category: jar
    contents: nails
    position: [0.55, 0.45, 0.06]
  - id: knife-1
    category: utility knife
    position: [0.1, 0.15, 0.01]
  - id: glasses-1
    category: safety glasses
    position: [-0.4, 0.6, 0.02]
  - id: pencil-1
    category: pencil
    kind: carpenter's
    position: [0.15, 0.2, 0.01]
  - id: gloves-1
    category: work gloves
    material: leather
    position: [-0.15, 0.65, 0.02]
