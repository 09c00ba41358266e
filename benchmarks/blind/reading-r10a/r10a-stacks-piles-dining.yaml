name: r10a-stacks-piles-dining
batch: "reading-r10a"
style: "stacks-piles"
description: >
  On the dining table there's a stack of plates waiting to go back in the cupboard. From the
  bottom up: two big white dinner plates, then a smaller blue side plate, then a chipped
  saucer on the very top. To the right of the stack is a pile of three linen napkins, and
  beside those, further right, two cereal bowls stacked one inside the other with a teaspoon
  left in the top one.
requests:
  - text: the plate at the bottom
    targets: [plate-1]
  - text: a white plate
    targets: [plate-1, plate-2]
  - text: the chipped saucer
    targets: [saucer-1]
  - text: the blue plate
    targets: [plate-3]
  - text: a napkin
    targets: [napkin-1, napkin-2, napkin-3]
  - text: the bowl underneath
    targets: [bowl-1]
  - text: that teaspoon
    targets: [teaspoon-1]
objects:
  - id: plate-1
    category: plate
    position: [-0.25, 0.4, 0.01]
    rests_on: table
    color: white
    kind: dinner
    size: 3
  - id: plate-2
    category: plate
    position: [-0.25, 0.4, 0.03]
    rests_on: plate-1
    color: white
    kind: dinner
    size: 3
  - id: plate-3
    category: plate
    position: [-0.25, 0.4, 0.05]
    rests_on: plate-2
    color: blue
    kind: side
    size: 2
  - id: saucer-1
    category: saucer
    position: [-0.25, 0.4, 0.065]
    rests_on: plate-3
    state: chipped
  - id: napkin-1
    category: napkin
    position: [0.05, 0.4, 0.004]
    material: linen
  - id: napkin-2
    category: napkin
    position: [0.05, 0.4, 0.01]
    rests_on: napkin-1
    material: linen
  - id: napkin-3
    category: napkin
    position: [0.05, 0.4, 0.016]
    rests_on: napkin-2
    material: linen
  - id: bowl-1
    category: bowl
    position: [0.35, 0.4, 0.03]
    kind: cereal
  - id: bowl-2
    category: bowl
    position: [0.35, 0.4, 0.05]
    rests_on: bowl-1
    kind: cereal
  - id: teaspoon-1
    category: teaspoon
    position: [0.35, 0.4, 0.06]
    in: bowl-2
