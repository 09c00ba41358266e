name: r12b-stacks-piles-dining
batch: "reading-r12b"
style: "stacks-piles"
description: >
  After clearing up there are two stacks of plates on the dining table. The left
  stack is four dinner plates, all white except the bottom one, which is blue,
  and someone has balanced a cup on the very top. The right stack is three
  smaller side plates, and the top one of those has a crack across it. Next to
  the side plates is a neat pile of three folded red napkins.
requests:
  - text: the blue plate
    targets: [plate-l1]
  - text: the cracked plate
    targets: [plate-r3]
  - text: a white plate
    targets: [plate-l2, plate-l3, plate-l4]
  - text: could I have a side plate
    targets: [plate-r1, plate-r2, plate-r3]
  - text: the cup
    targets: [cup-1]
  - text: a napkin
    targets: [napkin-1, napkin-2, napkin-3]
objects:
  - id: plate-l1
    category: plate
    position: [-0.3, 0.4, 0.01]
    kind: dinner
    color: blue
    size: 2
  - id: plate-l2
    category: plate
    position: [-0.3, 0.4, 0.03]
    rests_on: plate-l1
    kind: dinner
    color: white
    size: 2
  - id: plate-l3
    category: plate
    position: [-0.3, 0.4, 0.05]
    rests_on: plate-l2
    kind: dinner
    color: white
    size: 2
  - id: plate-l4
    category: plate
    position: [-0.3, 0.4, 0.07]
    rests_on: plate-l3
    kind: dinner
    color: white
    size: 2
  - id: cup-1
    category: cup
    position: [-0.3, 0.4, 0.12]
    rests_on: plate-l4
  - id: plate-r1
    category: plate
    position: [0.15, 0.4, 0.01]
    kind: side
    size: 1
  - id: plate-r2
    category: plate
    position: [0.15, 0.4, 0.03]
    rests_on: plate-r1
    kind: side
    size: 1
  - id: plate-r3
    category: plate
    position: [0.15, 0.4, 0.05]
    rests_on: plate-r2
    kind: side
    size: 1
    state: cracked
  - id: napkin-1
    category: napkin
    position: [0.4, 0.35, 0.005]
    color: red
    state: folded
  - id: napkin-2
    category: napkin
    position: [0.4, 0.35, 0.015]
    rests_on: napkin-1
    color: red
    state: folded
  - id: napkin-3
    category: napkin
    position: [0.4, 0.35, 0.025]
    rests_on: napkin-2
    color: red
    state: folded
