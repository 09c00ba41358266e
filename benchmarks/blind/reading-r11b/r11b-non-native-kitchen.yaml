name: r11b-non-native-kitchen
batch: "reading-r11b"
style: "non-native"
description: >
  On kitchen table there is many things. One big pot with the lid, inside is soup from
  yesterday. Beside of pot are two bowls, one white and one is blue with flowers. The bread
  is on wooden board and also the knife for bread is on board. Bottle of olive oil is near to
  window side, I mean at back. Salt shaker is in front, please don't take it away, is for my
  mother, she is coming later.
requests:
  - text: bring me the pot
    targets: [pot-1]
  - text: a bowl
    targets: [bowl-1, bowl-2]
  - text: the blue bowl with flowers
    targets: [bowl-2]
  - text: the bread knife
    targets: [knife-1]
  - text: the olive oil
    targets: [bottle-1]
  - text: just the lid
    targets: [lid-1]
objects:
  - {id: pot-1, category: pot, position: [-0.3, 0.4, 0.1], size: big, contents: soup}
  - {id: lid-1, category: lid, position: [-0.3, 0.4, 0.205], rests_on: pot-1}
  - {id: bowl-1, category: bowl, position: [-0.05, 0.4, 0.04], color: white}
  - {id: bowl-2, category: bowl, position: [0.1, 0.4, 0.04], color: blue, pattern: flowers}
  - {id: board-1, category: board, position: [0.35, 0.25, 0.01], material: wooden}
  - {id: bread-1, category: bread, position: [0.35, 0.27, 0.06], rests_on: board-1}
  - {id: knife-1, category: knife, position: [0.35, 0.17, 0.025], rests_on: board-1, kind: bread knife}
  - {id: bottle-1, category: bottle, position: [0.1, 0.65, 0.13], contents: olive oil}
  - {id: shaker-1, category: salt shaker, position: [0.0, 0.08, 0.04]}
