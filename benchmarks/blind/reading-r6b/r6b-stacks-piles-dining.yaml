name: r6b-stacks-piles-dining
batch: "reading-r6b"
style: "stacks-piles"
description: >
  The dishes have been stacked up at the left end of the dining table. The plate
  stack, from the bottom up: a big white dinner plate, another big white dinner
  plate, a blue side plate, and a small white one with a chipped rim on top.
  Just to the right of it is a stack of three bowls, the biggest at the bottom
  in green, then a cream one, then the smallest, green again. A teacup sits on
  its saucer in front of the bowls.
requests:
  - text: the plate on top
    targets: [plate-4]
  - text: the blue plate
    targets: [plate-3]
  - text: a dinner plate
    targets: [plate-1, plate-2]
  - text: a green bowl
    targets: [bowl-1, bowl-3]
  - text: the cream bowl
    targets: [bowl-2]
  - text: the saucer
    targets: [saucer-1]
objects:
  - id: plate-1
    category: plate
    position: [-0.45, 0.35, 0.01]
    color: white
    kind: dinner
    size: 3
  - id: plate-2
    category: plate
    position: [-0.45, 0.35, 0.025]
    rests_on: plate-1
    color: white
    kind: dinner
    size: 3
  - id: plate-3
    category: plate
    position: [-0.45, 0.35, 0.04]
    rests_on: plate-2
    color: blue
    kind: side
  - id: plate-4
    category: plate
    position: [-0.45, 0.35, 0.055]
    rests_on: plate-3
    color: white
    size: 1
    state: chipped
  - id: bowl-1
    category: bowl
    position: [-0.20, 0.38, 0.04]
    color: green
    size: 3
  - id: bowl-2
    category: bowl
    position: [-0.20, 0.38, 0.06]
    rests_on: bowl-1
    color: cream
    size: 2
  - id: bowl-3
    category: bowl
    position: [-0.20, 0.38, 0.08]
    rests_on: bowl-2
    color: green
    size: 1
  - id: saucer-1
    category: saucer
    position: [-0.20, 0.15, 0.01]
  - id: cup-1
    category: teacup
    position: [-0.20, 0.15, 0.05]
    rests_on: saucer-1
