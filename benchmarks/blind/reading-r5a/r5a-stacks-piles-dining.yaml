name: r5a-stacks-piles-dining
batch: "reading-r5a"
style: "stacks-piles"
description: >
  After dinner the plates ended up in one stack on the left. From the bottom
  up: a big white dinner plate, another big white one, then a smaller blue
  side plate, and on top a small blue one with a chip in the rim. On the right
  there's a tower of three bowls, the bottom one green and the two above it
  yellow, with a spoon balanced across the top bowl. Two folded napkins lie
  one on top of the other in the middle.
requests:
  - text: the chipped plate
    targets: [plate-4]
  - text: one of the big white plates
    targets: [plate-1, plate-2]
  - text: the bottom bowl
    targets: [bowl-1]
  - text: the spoon
    targets: [spoon-1]
  - text: a yellow bowl
    targets: [bowl-2, bowl-3]
  - text: the red plate
    targets: []
  - text: a napkin
    targets: [napkin-1, napkin-2]
objects:
  - {id: plate-1, category: plate, position: [-0.35, 0.35, 0.01], color: white, size: 2, kind: dinner}
  - {id: plate-2, category: plate, position: [-0.35, 0.35, 0.03], rests_on: plate-1, color: white, size: 2}
  - {id: plate-3, category: plate, position: [-0.35, 0.35, 0.05], rests_on: plate-2, color: blue, size: 1, kind: side}
  - {id: plate-4, category: plate, position: [-0.35, 0.35, 0.07], rests_on: plate-3, color: blue, size: 1, state: chipped}
  - {id: bowl-1, category: bowl, position: [0.35, 0.35, 0.04], color: green}
  - {id: bowl-2, category: bowl, position: [0.35, 0.35, 0.09], rests_on: bowl-1, color: yellow}
  - {id: bowl-3, category: bowl, position: [0.35, 0.35, 0.14], rests_on: bowl-2, color: yellow}
  - {id: spoon-1, category: spoon, position: [0.35, 0.35, 0.19], rests_on: bowl-3}
  - {id: napkin-1, category: napkin, position: [0.00, 0.30, 0.005], state: folded}
  - {id: napkin-2, category: napkin, position: [0.00, 0.30, 0.015], rests_on: napkin-1, state: folded}
