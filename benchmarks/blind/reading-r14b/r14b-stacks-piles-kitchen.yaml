name: r14b-stacks-piles-kitchen
batch: "reading-r14b"
style: "stacks-piles"
description: >-
  The dish rack is full so the clean stuff is piled on the counter. There's a
  stack of four plates: two big dinner plates at the bottom, then two side
  plates on top of those. Next to it is a tower of three bowls, and the one on
  top is the chipped one. Two frying pans are stacked, the small one sitting in
  the big one. Then there's a cutting board lying flat with a tea towel folded
  on it, and the cheese grater is sitting on the towel.
requests:
  - text: a side plate
    targets: [plate-3, plate-4]
  - text: a dinner plate
    targets: [plate-1, plate-2]
  - text: the chipped bowl
    targets: [bowl-3]
  - text: the big frying pan
    targets: [pan-1]
  - text: the cutting board
    targets: [board-1]
  - text: the bowl at the bottom
    targets: [bowl-1]
  - text: grater
    targets: [grater-1]
objects:
  - id: plate-1
    category: plate
    position: [-0.40, 0.40, 0.01]
    kind: dinner
    size: 2
  - id: plate-2
    category: plate
    position: [-0.40, 0.40, 0.03]
    rests_on: plate-1
    kind: dinner
    size: 2
  - id: plate-3
    category: plate
    position: [-0.40, 0.40, 0.05]
    rests_on: plate-2
    kind: side
    size: 1
  - id: plate-4
    category: plate
    position: [-0.40, 0.40, 0.07]
    rests_on: plate-3
    kind: side
    size: 1
  - id: bowl-1
    category: bowl
    position: [-0.15, 0.45, 0.03]
  - id: bowl-2
    category: bowl
    position: [-0.15, 0.45, 0.06]
    rests_on: bowl-1
  - id: bowl-3
    category: bowl
    position: [-0.15, 0.45, 0.09]
    rests_on: bowl-2
    state: chipped
  - id: pan-1
    category: frying pan
    position: [0.15, 0.50, 0.03]
    size: 2
  - id: pan-2
    category: frying pan
    position: [0.15, 0.50, 0.05]
    rests_on: pan-1
    size: 1
  - id: board-1
    category: cutting board
    position: [0.40, 0.25, 0.01]
  - id: towel-1
    category: tea towel
    position: [0.40, 0.25, 0.03]
    rests_on: board-1
    state: folded
  - id: grater-1
    category: grater
    position: [0.40, 0.25, 0.09]
    rests_on: towel-1
    kind: cheese
