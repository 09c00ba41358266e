name: r4a-digits-garage
batch: "reading-r4a"
style: "digits"
description: >
  Garage bench: 4 screwdrivers standing in a jar, a couple of adjustable
  wrenches, 2 rolls of duct tape (1 silver, 1 black), a box of 100 nails, 1
  hammer and a pair of pliers. There's also a torch with 3 AA batteries lying
  loose next to it.
requests:
  - text: "a screwdriver"
    targets: [screwdriver-1, screwdriver-2, screwdriver-3, screwdriver-4]
  - text: "the black tape"
    targets: [tape-2]
  - text: "some duct tape"
    targets: [tape-1, tape-2]
  - text: "a wrench"
    targets: [wrench-1, wrench-2]
  - text: "an AA battery"
    targets: [battery-1, battery-2, battery-3]
  - text: "the pliers"
    targets: [pliers-1]
objects:
  - id: jar-1
    category: jar
    position: [-0.4, 0.5, 0.08]
  - id: screwdriver-1
    category: screwdriver
    position: [-0.42, 0.49, 0.12]
    in: jar-1
  - id: screwdriver-2
    category: screwdriver
    position: [-0.38, 0.49, 0.12]
    in: jar-1
  - id: screwdriver-3
    category: screwdriver
    position: [-0.42, 0.52, 0.12]
    in: jar-1
  - id: screwdriver-4
    category: screwdriver
    position: [-0.38, 0.52, 0.12]
    in: jar-1
  - id: wrench-1
    category: wrench
    position: [-0.1, 0.3, 0.01]
    kind: adjustable
  - id: wrench-2
    category: wrench
    position: [0.0, 0.3, 0.01]
    kind: adjustable
  - id: tape-1
    category: tape
    position: [0.2, 0.45, 0.025]
    kind: duct
    color: silver
  - id: tape-2
    category: tape
    position: [0.3, 0.45, 0.025]
    kind: duct
    color: black
  - id: box-1
    category: box
    position: [0.45, 0.55, 0.03]
    contents: nails
    count: "100"
  - id: hammer-1
    category: hammer
    position: [0.2, 0.2, 0.02]
  - id: pliers-1
    category: pliers
    position: [0.38, 0.2, 0.01]
  - id: torch-1
    category: torch
    position: [-0.05, 0.65, 0.02]
  - id: battery-1
    category: battery
    position: [0.05, 0.63, 0.007]
    kind: aa
  - id: battery-2
    category: battery
    position: [0.08, 0.63, 0.007]
    kind: aa
  - id: battery-3
    category: battery
    position: [0.11, 0.63, 0.007]
    kind: aa
