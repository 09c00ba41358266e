name: r13b-stacks-piles-dining
batch: "reading-r13b"
style: "stacks-piles"
description: >
  After dinner everything got piled up at the near end of the table. On the left
  there's a stack of plates: from the bottom up, two white dinner plates, then a
  blue side plate, and a little white saucer perched on top. Next to that is a
  tower of three bowls, two green ones underneath and a yellow one on top. On the
  right, the cutlery is heaped on a folded napkin, the knife lying flat on the
  napkin and two forks crossed on top of the knife.
requests:
  - text: the blue plate
    targets: [plate-3]
  - text: the plate at the very bottom
    targets: [plate-1]
  - text: a white dinner plate
    targets: [plate-1, plate-2]
  - text: the yellow bowl
    targets: [bowl-3]
  - text: a green bowl
    targets: [bowl-1, bowl-2]
  - text: the napkin
    targets: [napkin-1]
  - text: a fork
    targets: [fork-1, fork-2]
objects:
  - id: plate-1
    category: plate
    position: [-0.40, 0.20, 0.01]
    color: white
    kind: dinner
  - id: plate-2
    category: plate
    position: [-0.40, 0.20, 0.03]
    rests_on: plate-1
    color: white
    kind: dinner
  - id: plate-3
    category: plate
    position: [-0.40, 0.20, 0.05]
    rests_on: plate-2
    color: blue
    kind: side
  - id: saucer-1
    category: saucer
    position: [-0.40, 0.20, 0.065]
    rests_on: plate-3
    color: white
  - id: bowl-1
    category: bowl
    position: [-0.05, 0.22, 0.035]
    color: green
  - id: bowl-2
    category: bowl
    position: [-0.05, 0.22, 0.06]
    rests_on: bowl-1
    color: green
  - id: bowl-3
    category: bowl
    position: [-0.05, 0.22, 0.085]
    rests_on: bowl-2
    color: yellow
  - id: napkin-1
    category: napkin
    position: [0.35, 0.20, 0.005]
    state: folded
  - id: knife-1
    category: knife
    position: [0.35, 0.20, 0.015]
    rests_on: napkin-1
  - id: fork-1
    category: fork
    position: [0.34, 0.20, 0.025]
    rests_on: knife-1
  - id: fork-2
    category: fork
    position: [0.36, 0.20, 0.03]
    rests_on: knife-1
