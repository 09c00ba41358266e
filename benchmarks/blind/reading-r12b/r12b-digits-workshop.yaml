name: r12b-digits-workshop
batch: "reading-r12b"
style: "digits"
description: >
  Workbench: 3 screwdrivers, 2 flat and 1 phillips. 1 claw hammer. A pair of
  pliers. 2 tins of paint, both white, 1 open. A couple of paintbrushes, 1 wide,
  1 narrow. 4 AA batteries in a row. A jar of nails at the back.
requests:
  - text: a flat screwdriver
    targets: [screwdriver-1, screwdriver-2]
  - text: the phillips screwdriver
    targets: [screwdriver-3]
  - text: I need a battery
    targets: [battery-1, battery-2, battery-3, battery-4]
  - text: the open tin of paint
    targets: [tin-1]
  - text: the wide brush
    targets: [brush-1]
  - text: pass the nails
    targets: [jar-1]
  - text: hand me the tape measure
    targets: []
objects:
  - id: screwdriver-1
    category: screwdriver
    position: [-0.5, 0.2, 0.015]
    kind: flat
  - id: screwdriver-2
    category: screwdriver
    position: [-0.45, 0.2, 0.015]
    kind: flat
  - id: screwdriver-3
    category: screwdriver
    position: [-0.4, 0.2, 0.015]
    kind: phillips
  - id: hammer-1
    category: hammer
    position: [-0.2, 0.3, 0.02]
    kind: claw
  - id: pliers-1
    category: pliers
    position: [-0.05, 0.2, 0.01]
  - id: tin-1
    category: tin
    position: [0.25, 0.45, 0.06]
    contents: paint
    color: white
    state: open
  - id: tin-2
    category: tin
    position: [0.38, 0.45, 0.06]
    contents: paint
    color: white
  - id: brush-1
    category: paintbrush
    position: [0.3, 0.2, 0.01]
    width: wide
  - id: brush-2
    category: paintbrush
    position: [0.38, 0.22, 0.01]
    width: narrow
  - id: battery-1
    category: battery
    position: [0.05, 0.4, 0.007]
    kind: aa
  - id: battery-2
    category: battery
    position: [0.07, 0.4, 0.007]
    kind: aa
  - id: battery-3
    category: battery
    position: [0.09, 0.4, 0.007]
    kind: aa
  - id: battery-4
    category: battery
    position: [0.11, 0.4, 0.007]
    kind: aa
  - id: jar-1
    category: jar
    position: [0.0, 0.7, 0.06]
    contents: nails
