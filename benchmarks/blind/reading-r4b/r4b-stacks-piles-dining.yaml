name: r4b-stacks-piles-dining
batch: "reading-r4b"
style: "stacks-piles"
description: >
  At the far end of the dining table there are two stacks waiting to be put away.
  The left stack, from the bottom up: a big white dinner plate, another big white
  one, and then a smaller blue side plate on top. The right stack is three green
  soup bowls stacked up, with a spoon lying across the top bowl. In
  between the two stacks the napkins are folded in a pile of four; the top one is
  red and the rest are white.
requests:
  - text: the blue plate
    targets: [plate-3]
  - text: a white dinner plate
    targets: [plate-1, plate-2]
  - text: the bottom plate of the left stack
    targets: [plate-1]
  - text: the red napkin
    targets: [napkin-4]
  - text: a white napkin
    targets: [napkin-1, napkin-2, napkin-3]
  - text: the top bowl
    targets: [bowl-3]
  - text: the spoon
    targets: [spoon-1]
objects:
  - {id: plate-1, category: plate, kind: dinner, color: white, size: 2, position: [-0.30, 0.65, 0.01]}
  - {id: plate-2, category: plate, kind: dinner, color: white, size: 2, rests_on: plate-1, position: [-0.30, 0.65, 0.03]}
  - {id: plate-3, category: plate, kind: side, color: blue, size: 1, rests_on: plate-2, position: [-0.30, 0.65, 0.05]}
  - {id: bowl-1, category: bowl, kind: soup, color: green, position: [0.30, 0.65, 0.03]}
  - {id: bowl-2, category: bowl, kind: soup, color: green, rests_on: bowl-1, position: [0.30, 0.65, 0.05]}
  - {id: bowl-3, category: bowl, kind: soup, color: green, rests_on: bowl-2, position: [0.30, 0.65, 0.07]}
  - {id: spoon-1, category: spoon, rests_on: bowl-3, position: [0.30, 0.65, 0.10]}
  - {id: napkin-1, category: napkin, color: white, position: [0.0, 0.65, 0.002]}
  - {id: napkin-2, category: napkin, color: white, rests_on: napkin-1, position: [0.0, 0.65, 0.006]}
  - {id: napkin-3, category: napkin, color: white, rests_on: napkin-2, position: [0.0, 0.65, 0.010]}
  - {id: napkin-4, category: napkin, color: red, rests_on: napkin-3, position: [0.0, 0.65, 0.014]}
