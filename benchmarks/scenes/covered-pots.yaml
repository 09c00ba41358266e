name: covered-pots
description: >
  Three pots with lids stand in a row: a red pot of soup on the left, a black pot of rice
  in the middle and a blue pot of pasta on the right. Each pot has a lid of its own
  colour.
requests:
  - text: bring me a pot
    targets: [pot-1, pot-2, pot-3]
  - text: give me something to eat
    targets: [pot-1, pot-2, pot-3]
  - text: the rice
    targets: [pot-2]
objects:
  - {id: pot-1, category: pot, position: [-0.25, 0.45, 0.06], color: red, contents: soup}
  - {id: lid-1, category: lid, position: [-0.25, 0.45, 0.125], rests_on: pot-1, color: red}
  - {id: pot-2, category: pot, position: [0.0, 0.45, 0.06], color: black, contents: rice}
  - {id: lid-2, category: lid, position: [0.0, 0.45, 0.125], rests_on: pot-2, color: black}
  - {id: pot-3, category: pot, position: [0.25, 0.45, 0.06], color: blue, contents: pasta}
  - {id: lid-3, category: lid, position: [0.25, 0.45, 0.125], rests_on: pot-3, color: blue}
