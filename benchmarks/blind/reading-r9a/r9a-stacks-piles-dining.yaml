name: r9a-stacks-piles-dining
batch: "reading-r9a"
style: "stacks-piles"
description: >
  After dinner everything got piled up at one end. On the left there's a stack of plates, from the
  bottom up: two big white dinner plates, then a blue side plate, then a small chipped saucer on top.
  Beside that, bowls nested in each other, three of them, the red one innermost. On the right a tower
  of four paper cups, the top one still has a bit of lemonade in it. A fork is lying across the top
  of the plate stack, on the saucer.
requests:
  - text: the blue plate
    targets: [plate-3]
  - text: the saucer
    targets: [saucer-1]
  - text: a dinner plate
    targets: [plate-1, plate-2]
  - text: the red bowl
    targets: [bowl-3]
  - text: the cup with lemonade
    targets: [cup-4]
  - text: the bottom paper cup
    targets: [cup-1]
  - text: the fork
    targets: [fork-1]
objects:
  - id: plate-1
    category: plate
    position: [-0.45, 0.30, 0.01]
    color: white
    kind: dinner plate
    size: 3
  - id: plate-2
    category: plate
    position: [-0.45, 0.30, 0.03]
    rests_on: plate-1
    color: white
    kind: dinner plate
    size: 3
  - id: plate-3
    category: plate
    position: [-0.45, 0.30, 0.05]
    rests_on: plate-2
    color: blue
    kind: side plate
    size: 2
  - id: saucer-1
    category: saucer
    position: [-0.45, 0.30, 0.07]
    rests_on: plate-3
    state: chipped
    size: 1
  - id: fork-1
    category: fork
    position: [-0.45, 0.30, 0.085]
    rests_on: saucer-1
  - id: bowl-1
    category: bowl
    position: [-0.15, 0.30, 0.04]
  - id: bowl-2
    category: bowl
    position: [-0.15, 0.30, 0.05]
    rests_on: bowl-1
  - id: bowl-3
    category: bowl
    position: [-0.15, 0.30, 0.06]
    rests_on: bowl-2
    color: red
  - id: cup-1
    category: paper cup
    position: [0.40, 0.30, 0.05]
  - id: cup-2
    category: paper cup
    position: [0.40, 0.30, 0.07]
    rests_on: cup-1
  - id: cup-3
    category: paper cup
    position: [0.40, 0.30, 0.09]
    rests_on: cup-2
  - id: cup-4
    category: paper cup
    position: [0.40, 0.30, 0.11]
    rests_on: cup-3
    contents: lemonade
