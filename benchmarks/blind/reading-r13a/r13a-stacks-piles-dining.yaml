name: r13a-stacks-piles-dining
batch: "reading-r13a"
style: "stacks-piles"
description: >
  After dinner everything got stacked at the end of the dining table. There's a
  pile of four dinner plates, from the bottom up: white, white, blue, and a
  chipped white one on top. Next to it is a stack of three green side plates
  with the butter knife resting on the top one. Then a tower of two bowls, the
  bigger one underneath, with a spoon left in the top bowl. Last, two folded
  napkins, the red one lying on the yellow one.
requests:
  - text: "the blue plate"
    targets: [plate-3]
  - text: "the chipped plate"
    targets: [plate-4]
  - text: "a green plate"
    targets: [plate-5, plate-6, plate-7]
  - text: "the bigger bowl"
    targets: [bowl-1]
  - text: "the red napkin"
    targets: [napkin-2]
  - text: "a white dinner plate"
    targets: [plate-1, plate-2, plate-4]
  - text: "the plate at the very bottom of the big pile"
    targets: [plate-1]
objects:
  - id: plate-1
    category: plate
    position: [-0.40, 0.40, 0.01]
    kind: dinner plate
    color: white
  - id: plate-2
    category: plate
    position: [-0.40, 0.40, 0.03]
    rests_on: plate-1
    kind: dinner plate
    color: white
  - id: plate-3
    category: plate
    position: [-0.40, 0.40, 0.05]
    rests_on: plate-2
    kind: dinner plate
    color: blue
  - id: plate-4
    category: plate
    position: [-0.40, 0.40, 0.07]
    rests_on: plate-3
    kind: dinner plate
    color: white
    state: chipped
  - id: plate-5
    category: plate
    position: [-0.10, 0.40, 0.01]
    kind: side plate
    color: green
  - id: plate-6
    category: plate
    position: [-0.10, 0.40, 0.03]
    rests_on: plate-5
    kind: side plate
    color: green
  - id: plate-7
    category: plate
    position: [-0.10, 0.40, 0.05]
    rests_on: plate-6
    kind: side plate
    color: green
  - id: knife-1
    category: knife
    position: [-0.10, 0.40, 0.065]
    rests_on: plate-7
    kind: butter knife
  - id: bowl-1
    category: bowl
    position: [0.18, 0.40, 0.04]
    size: 2
  - id: bowl-2
    category: bowl
    position: [0.18, 0.40, 0.08]
    rests_on: bowl-1
    size: 1
  - id: spoon-1
    category: spoon
    position: [0.18, 0.40, 0.09]
    in: bowl-2
  - id: napkin-1
    category: napkin
    position: [0.42, 0.40, 0.01]
    color: yellow
    state: folded
  - id: napkin-2
    category: napkin
    position: [0.42, 0.40, 0.03]
    rests_on: napkin-1
    color: red
    state: folded
