name: r12a-typos-workshop
batch: "reading-r12a"
style: "typos"
description: >
  On the workbench theres a hamer, two screwdrivres (one is the red handel
  one), a box of nails, a tape measrue, a spirit levle and a pair of pilers.
  The drill is at the back and its batery is next to it, not atached.
requests:
  - text: the screwdriver with the red handle
    targets: [screwdriver-1]
  - text: a screwdriver
    targets: [screwdriver-1, screwdriver-2]
  - text: hand me the hammer
    targets: [hammer-1]
  - text: the drill battery
    targets: [battery-1]
  - text: the box of nails
    targets: [box-1]
  - text: pliers
    targets: [pliers-1]
objects:
  - id: hammer-1
    category: hammer
    position: [-0.4, 0.2, 0.02]
  - id: screwdriver-1
    category: screwdriver
    position: [-0.2, 0.15, 0.015]
    handle: red
  - id: screwdriver-2
    category: screwdriver
    position: [-0.15, 0.15, 0.015]
  - id: box-1
    category: box
    position: [0.05, 0.3, 0.03]
    contents: nails
  - id: tape-1
    category: tape measure
    position: [0.2, 0.2, 0.03]
  - id: level-1
    category: spirit level
    position: [0.0, 0.1, 0.02]
  - id: pliers-1
    category: pliers
    position: [0.35, 0.15, 0.01]
  - id: drill-1
    category: drill
    position: [-0.1, 0.65, 0.08]
  - id: battery-1
    category: battery
    position: [0.05, 0.65, 0.03]
    state: detached
