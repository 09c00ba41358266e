name: r11a-terse-list-workbench
batch: "reading-r11a"
style: "terse-list"
description: >
  hammer. tape measure, yellow. box of screws. two screwdrivers, one flat, one Phillips. pencil. safety glasses.
requests:
  - text: "a screwdriver"
    targets: [screwdriver-1, screwdriver-2]
  - text: "pass me the Phillips"
    targets: [screwdriver-2]
  - text: "the yellow thing"
    targets: [tape-1]
  - text: "I need some screws"
    targets: [box-1]
  - text: "the hammer"
    targets: [hammer-1]
  - text: "the cordless drill"
    targets: []
objects:
  - id: hammer-1
    category: hammer
    position: [-0.35, 0.3, 0.02]
  - id: tape-1
    category: tape measure
    position: [-0.05, 0.5, 0.03]
    color: yellow
  - id: box-1
    category: box
    position: [0.3, 0.55, 0.03]
    contents: screws
  - id: screwdriver-1
    category: screwdriver
    position: [0.15, 0.2, 0.015]
    kind: flat
  - id: screwdriver-2
    category: screwdriver
    position: [0.22, 0.22, 0.015]
    kind: phillips
  - id: pencil-1
    category: pencil
    position: [0.4, 0.15, 0.005]
  - id: glasses-1
    category: safety glasses
    position: [-0.1, 0.7, 0.03]
