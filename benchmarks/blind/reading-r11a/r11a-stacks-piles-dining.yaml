name: r11a-stacks-piles-dining
batch: "reading-r11a"
style: "stacks-piles"
description: >
  At the sideboard end of the dining table there are two stacks of plates. The left
  stack is four dinner plates, all white apart from the bottom one, which is blue. The
  right stack is three side plates, and the one on top has a chip in the rim. Two
  folded napkins sit one on top of the other in between the stacks. Further back
  there's a cake stand with a single cupcake sitting on it.
requests:
  - text: "the blue plate"
    targets: [plate-l1]
  - text: "the top dinner plate"
    targets: [plate-l4]
  - text: "a side plate"
    targets: [plate-r1, plate-r2, plate-r3]
  - text: "the chipped plate"
    targets: [plate-r3]
  - text: "a white plate"
    targets: [plate-l2, plate-l3, plate-l4]
  - text: "the cupcake"
    targets: [cupcake-1]
  - text: "a napkin"
    targets: [napkin-1, napkin-2]
objects:
  - id: plate-l1
    category: plate
    position: [-0.3, 0.35, 0.01]
    kind: dinner
    color: blue
  - id: plate-l2
    category: plate
    position: [-0.3, 0.35, 0.03]
    rests_on: plate-l1
    kind: dinner
    color: white
  - id: plate-l3
    category: plate
    position: [-0.3, 0.35, 0.05]
    rests_on: plate-l2
    kind: dinner
    color: white
  - id: plate-l4
    category: plate
    position: [-0.3, 0.35, 0.07]
    rests_on: plate-l3
    kind: dinner
    color: white
  - id: plate-r1
    category: plate
    position: [0.3, 0.35, 0.01]
    kind: side
  - id: plate-r2
    category: plate
    position: [0.3, 0.35, 0.025]
    rests_on: plate-r1
    kind: side
  - id: plate-r3
    category: plate
    position: [0.3, 0.35, 0.04]
    rests_on: plate-r2
    kind: side
    state: chipped
  - id: napkin-1
    category: napkin
    position: [0.0, 0.35, 0.005]
    state: folded
  - id: napkin-2
    category: napkin
    position: [0.0, 0.35, 0.015]
    rests_on: napkin-1
    state: folded
  - id: stand-1
    category: cake stand
    position: [0.0, 0.7, 0.08]
  - id: cupcake-1
    category: cupcake
    position: [0.0, 0.7, 0.19]
    rests_on: stand-1
