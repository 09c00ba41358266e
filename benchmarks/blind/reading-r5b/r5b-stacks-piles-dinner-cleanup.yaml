name: r5b-stacks-piles-dinner-cleanup
batch: "reading-r5b"
style: "stacks-piles"
description: >
  After dinner I stacked everything into two piles on the table. The left stack,
  from the bottom up, is a white dinner plate, another white dinner plate, and
  then a blue side plate, with a fork lying across the top of it. The right
  stack is three soup bowls one inside the other; the top one is chipped.
requests:
  - text: the blue plate
    targets: [plate-3]
  - text: a white plate
    targets: [plate-1, plate-2]
  - text: the chipped bowl
    targets: [bowl-3]
  - text: the bottom bowl
    targets: [bowl-1]
  - text: the fork
    targets: [fork-1]
  - text: a bowl
    targets: [bowl-1, bowl-2, bowl-3]
objects:
  - {id: plate-1, category: plate, position: [-0.25, 0.30, 0.01], color: white, kind: dinner}
  - {id: plate-2, category: plate, position: [-0.25, 0.30, 0.03], rests_on: plate-1, color: white, kind: dinner}
  - {id: plate-3, category: plate, position: [-0.25, 0.30, 0.05], rests_on: plate-2, color: blue, kind: side}
  - {id: fork-1, category: fork, position: [-0.25, 0.30, 0.065], rests_on: plate-3}
  - {id: bowl-1, category: bowl, position: [0.25, 0.30, 0.04], kind: soup}
  - {id: bowl-2, category: bowl, position: [0.25, 0.30, 0.06], rests_on: bowl-1, kind: soup}
  - {id: bowl-3, category: bowl, position: [0.25, 0.30, 0.08], rests_on: bowl-2, kind: soup, state: chipped}
