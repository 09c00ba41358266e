name: covered-pots
description: >
  Three pots with lids stand in a row: a red pot of soup on the left, a black pot of rice
  in the middle and a blue pot of pasta on the right. Each pot has a lid of its own
  colour.
requests:
  - text: bring me a pot
    targets: [pot-1, pot-2, pot-3]
  - text: give me something to eat
    targets: [soup-1, rice-1, pasta-1]
  - text: the rice
    targets: [rice-1]
objects:
  - {id: pot-1, category: pot, position: [-0.25, 0.45, 0.06], color: red}
  - {id: lid-1, category: lid, position: [-0.25, 0.45, 0.125], rests_on: pot-1, color: red}
  - {id: soup-1, category: soup, position: [-0.25, 0.45, 0.04], in: pot-1}
  - {id: pot-2, category: pot, position: [0.0, 0.45, 0.06], color: black}
  - {id: lid-2, category: lid, position: [0.0, 0.45, 0.125], rests_on: pot-2, color: black}
  - {id: rice-1, category: rice, position: [0.0, 0.45, 0.04], in: pot-2}
  - {id: pot-3, category: pot, position: [0.25, 0.45, 0.06], color: blue}
  - {id: lid-3, category: lid, position: [0.25, 0.45, 0.125], rests_on: pot-3, color: blue}
  - {id: pasta-1, category: pasta, position: [0.25, 0.45, 0.04], in: pot-3}
