name: g9a-workshop-bench
batch: "grounding-r9a"
description: >
  A workshop bench with a claw hammer, a Phillips screwdriver, a flathead
  screwdriver, a DeWalt cordless drill, a tape measure, a utility knife, a jar
  of assorted screws, a roll of duct tape, a pair of safety glasses, and a
  half-empty can of Monster.
requests:
  - text: I need to knock this nail back in
    kind: use
    targets: [hammer-1]
  - text: grab the DeWalt for me
    kind: brand
    targets: [drill-1]
  - text: one of the screwdrivers, but not the Phillips
    kind: negation
    targets: [screwdriver-2]
  - text: hand me that jar, the one with the screws
    kind: reference
    targets: [jar-1]
  - text: something sharp
    kind: property
    targets: [knife-1]
    why: the screwdrivers are pointed but not sharp like the utility knife's blade
  - text: a screwdriver or the drill, I'm not fussy
    kind: alternative
    targets: [screwdriver-1, screwdriver-2, drill-1]
  - text: sawdust keeps getting in my eyes
    kind: need
    targets: [glasses-1]
  - text: any power tool that runs on a cord
    kind: combined
    targets: []
    why: the only power tool is the cordless drill
objects:
  - {id: hammer-1, category: hammer, kind: claw, position: [-0.50, 0.30, 0.02]}
  - {id: screwdriver-1, category: screwdriver, kind: phillips, position: [-0.35, 0.20, 0.01]}
  - {id: screwdriver-2, category: screwdriver, kind: flathead, position: [-0.30, 0.25, 0.01]}
  - {id: drill-1, category: drill, brand: dewalt, kind: cordless, position: [-0.10, 0.40, 0.10]}
  - {id: tape-1, category: tape measure, position: [0.05, 0.20, 0.03]}
  - {id: knife-1, category: utility knife, position: [0.15, 0.15, 0.01]}
  - {id: jar-1, category: jar, contents: screws, position: [0.25, 0.45, 0.06]}
  - {id: ducttape-1, category: duct tape, position: [0.35, 0.30, 0.03]}
  - {id: glasses-1, category: safety glasses, position: [0.45, 0.20, 0.02]}
  - {id: can-1, category: energy drink, brand: monster, state: half-empty, position: [0.55, 0.40, 0.08]}
