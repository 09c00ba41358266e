name: r6b-digits-workshop
batch: "reading-r6b"
style: "digits"
description: >
  On the bench: 6 wood screws in a little dish, a pair of pliers, 2 wrenches (a
  10 mm and a 13 mm), a couple of clamps at the back, 1 cordless drill with 2
  spare batteries next to it, and roughly 1/2 a roll of masking tape.
requests:
  - text: a screw
    targets: [screw-1, screw-2, screw-3, screw-4, screw-5, screw-6]
  - text: the pliers
    targets: [pliers-1]
  - text: the bigger wrench
    targets: [wrench-2]
  - text: a clamp
    targets: [clamp-1, clamp-2]
  - text: one of the spare batteries
    targets: [battery-1, battery-2]
  - text: the masking tape
    targets: [tape-1]
objects:
  - id: dish-1
    category: dish
    position: [-0.40, 0.20, 0.015]
    size: little
  - id: screw-1
    category: screw
    position: [-0.42, 0.19, 0.02]
    in: dish-1
    kind: wood
  - id: screw-2
    category: screw
    position: [-0.40, 0.19, 0.02]
    in: dish-1
    kind: wood
  - id: screw-3
    category: screw
    position: [-0.38, 0.19, 0.02]
    in: dish-1
    kind: wood
  - id: screw-4
    category: screw
    position: [-0.42, 0.21, 0.02]
    in: dish-1
    kind: wood
  - id: screw-5
    category: screw
    position: [-0.40, 0.21, 0.02]
    in: dish-1
    kind: wood
  - id: screw-6
    category: screw
    position: [-0.38, 0.21, 0.02]
    in: dish-1
    kind: wood
  - id: pliers-1
    category: pliers
    position: [-0.20, 0.15, 0.01]
  - id: wrench-1
    category: wrench
    position: [0.00, 0.15, 0.008]
    size: 10
  - id: wrench-2
    category: wrench
    position: [0.08, 0.15, 0.008]
    size: 13
  - id: clamp-1
    category: clamp
    position: [-0.15, 0.60, 0.04]
  - id: clamp-2
    category: clamp
    position: [0.00, 0.60, 0.04]
  - id: drill-1
    category: drill
    position: [0.30, 0.40, 0.08]
    kind: cordless
  - id: battery-1
    category: battery
    position: [0.42, 0.40, 0.03]
    kind: spare
  - id: battery-2
    category: battery
    position: [0.48, 0.40, 0.03]
    kind: spare
  - id: tape-1
    category: masking tape
    position: [0.30, 0.15, 0.02]
    state: half used
