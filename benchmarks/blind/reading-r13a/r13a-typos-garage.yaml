name: r13a-typos-garage
batch: "reading-r13a"
style: "typos"
description: >
  Workbech in the garage - green cordless dril, a box of screws, hamer, pair of
  plyers, two screwdriers (one flathead one phillips), roll of ducktape, saftey
  googles, and a tin of blue paint with the lid still on and a brush laying
  accross the top of it.
requests:
  - text: "the phillips screwdriver"
    targets: [screwdriver-2]
  - text: "a screwdriver"
    targets: [screwdriver-1, screwdriver-2]
  - text: "the paint tin"
    targets: [tin-1]
  - text: "pliers"
    targets: [pliers-1]
  - text: "the goggles"
    targets: [goggles-1]
  - text: "a spirit level"
    targets: []
objects:
  - id: drill-1
    category: drill
    position: [-0.45, 0.40, 0.10]
    color: green
    kind: cordless
  - id: box-1
    category: box
    position: [-0.25, 0.55, 0.03]
    contents: screws
  - id: hammer-1
    category: hammer
    position: [-0.20, 0.20, 0.02]
  - id: pliers-1
    category: pliers
    position: [0.00, 0.20, 0.01]
  - id: screwdriver-1
    category: screwdriver
    position: [0.12, 0.18, 0.015]
    kind: flathead
  - id: screwdriver-2
    category: screwdriver
    position: [0.18, 0.18, 0.015]
    kind: phillips
  - id: tape-1
    category: tape
    position: [0.05, 0.50, 0.03]
    kind: duct tape
  - id: goggles-1
    category: goggles
    position: [0.45, 0.20, 0.03]
    kind: safety
  - id: tin-1
    category: tin
    position: [0.35, 0.55, 0.06]
    contents: paint
    color: blue
    state: closed
  - id: brush-1
    category: brush
    position: [0.35, 0.55, 0.13]
    rests_on: tin-1
