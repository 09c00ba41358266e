name: r11b-stacks-piles-crockery
batch: "reading-r11b"
style: "stacks-piles"
description: >
  Two stacks of crockery on the kitchen table, waiting to go back in the cupboard. The left
  stack, from the bottom up: a big white dinner plate, two side plates, and a cereal bowl
  sitting on top. The right stack is all blue bowls, four of them, and the top one has a
  crack down one side. In front of the stacks there's a chopping board with half a loaf of
  bread on it.
requests:
  - text: the bowl on top of the left stack
    targets: [bowl-1]
  - text: the cracked bowl
    targets: [bowl-5]
  - text: a side plate
    targets: [plate-2, plate-3]
  - text: give me a blue bowl
    targets: [bowl-2, bowl-3, bowl-4, bowl-5]
  - text: the blue bowl at the very bottom
    targets: [bowl-2]
  - text: the dinner plate
    targets: [plate-1]
  - text: the bread
    targets: [bread-1]
objects:
  - {id: plate-1, category: plate, position: [-0.25, 0.45, 0.01], color: white, kind: dinner plate, size: 2}
  - {id: plate-2, category: plate, position: [-0.25, 0.45, 0.025], rests_on: plate-1, kind: side plate, size: 1}
  - {id: plate-3, category: plate, position: [-0.25, 0.45, 0.04], rests_on: plate-2, kind: side plate, size: 1}
  - {id: bowl-1, category: bowl, position: [-0.25, 0.45, 0.075], rests_on: plate-3, kind: cereal bowl}
  - {id: bowl-2, category: bowl, position: [0.25, 0.45, 0.03], color: blue}
  - {id: bowl-3, category: bowl, position: [0.25, 0.45, 0.055], rests_on: bowl-2, color: blue}
  - {id: bowl-4, category: bowl, position: [0.25, 0.45, 0.08], rests_on: bowl-3, color: blue}
  - {id: bowl-5, category: bowl, position: [0.25, 0.45, 0.105], rests_on: bowl-4, color: blue, state: cracked}
  - {id: board-1, category: chopping board, position: [0.0, 0.15, 0.01]}
  - {id: bread-1, category: bread, position: [0.0, 0.15, 0.06], rests_on: board-1, state: half a loaf}
