name: r7b-stacks-piles-dishes
batch: "reading-r7b"
style: "stacks-piles"
description: >
  Two stacks of clean dishes at the end of the kitchen table. The left stack is
  four white dinner plates, and the one on the very top is chipped. The right
  stack is shorter: from the bottom up, a green side plate, a blue side plate,
  and a bowl sitting on top of those. Next to them there's a pile of three tea
  towels, the striped one at the bottom.
requests:
  - text: the chipped plate
    targets: [plate-4]
  - text: I need the green plate
    targets: [plate-5]
  - text: the bowl
    targets: [bowl-1]
  - text: a tea towel
    targets: [towel-1, towel-2, towel-3]
  - text: the striped tea towel
    targets: [towel-1]
  - text: a white plate
    targets: [plate-1, plate-2, plate-3, plate-4]
objects:
  - id: plate-1
    category: plate
    position: [-0.30, 0.40, 0.01]
    color: white
    kind: dinner
  - id: plate-2
    category: plate
    position: [-0.30, 0.40, 0.03]
    rests_on: plate-1
    color: white
    kind: dinner
  - id: plate-3
    category: plate
    position: [-0.30, 0.40, 0.05]
    rests_on: plate-2
    color: white
    kind: dinner
  - id: plate-4
    category: plate
    position: [-0.30, 0.40, 0.07]
    rests_on: plate-3
    color: white
    kind: dinner
    state: chipped
  - id: plate-5
    category: plate
    position: [0.0, 0.40, 0.01]
    color: green
    kind: side
  - id: plate-6
    category: plate
    position: [0.0, 0.40, 0.03]
    rests_on: plate-5
    color: blue
    kind: side
  - id: bowl-1
    category: bowl
    position: [0.0, 0.40, 0.07]
    rests_on: plate-6
  - id: towel-1
    category: tea towel
    position: [0.30, 0.35, 0.005]
    pattern: striped
  - id: towel-2
    category: tea towel
    position: [0.30, 0.35, 0.015]
    rests_on: towel-1
  - id: towel-3
    category: tea towel
    position: [0.30, 0.35, 0.025]
    rests_on: towel-2
