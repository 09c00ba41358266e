name: r14a-stacks-piles-dresser
batch: "reading-r14a"
style: "stacks-piles"
description: >
  Kitchen dresser top, cleared for putting away. On the left there's a stack
  of four plates; from the bottom up: two big white dinner plates, then a
  blue side plate, and a chipped yellow one on top. In the middle, three grey
  cereal bowls stacked one inside the next. On the right, a pile of folded
  tea towels - red at the bottom, then a striped one, then a plain one - with
  a box of matches sitting on the very top of the pile.
requests:
  - text: the blue plate
    targets: [plate-3]
  - text: a white plate
    targets: [plate-1, plate-2]
  - text: the plate on top
    targets: [plate-4]
  - text: a bowl
    targets: [bowl-1, bowl-2, bowl-3]
  - text: the red tea towel
    targets: [towel-1]
  - text: the matches
    targets: [box-1]
  - text: the striped towel
    targets: [towel-2]
objects:
  - id: plate-1
    category: plate
    position: [-0.40, 0.30, 0.01]
    color: white
    kind: dinner
    size: 2
  - id: plate-2
    category: plate
    position: [-0.40, 0.30, 0.03]
    rests_on: plate-1
    color: white
    kind: dinner
    size: 2
  - id: plate-3
    category: plate
    position: [-0.40, 0.30, 0.05]
    rests_on: plate-2
    color: blue
    kind: side
    size: 1
  - id: plate-4
    category: plate
    position: [-0.40, 0.30, 0.07]
    rests_on: plate-3
    color: yellow
    state: chipped
  - id: bowl-1
    category: bowl
    position: [0.0, 0.30, 0.035]
    color: grey
    kind: cereal
  - id: bowl-2
    category: bowl
    position: [0.0, 0.30, 0.055]
    rests_on: bowl-1
    color: grey
    kind: cereal
  - id: bowl-3
    category: bowl
    position: [0.0, 0.30, 0.075]
    rests_on: bowl-2
    color: grey
    kind: cereal
  - id: towel-1
    category: tea towel
    position: [0.40, 0.30, 0.01]
    color: red
    state: folded
  - id: towel-2
    category: tea towel
    position: [0.40, 0.30, 0.03]
    rests_on: towel-1
    pattern: striped
    state: folded
  - id: towel-3
    category: tea towel
    position: [0.40, 0.30, 0.05]
    rests_on: towel-2
    pattern: plain
    state: folded
  - id: box-1
    category: box
    position: [0.40, 0.30, 0.07]
    rests_on: towel-3
    contents: matches
