name: r4b-non-native-kitchen
batch: "reading-r4b"
style: "non-native"
description: >
  Kitchen table, after we are cooking. Big pot with the lid, inside is soup of
  vegetables, still hot. Next of pot one wooden spoon and one ladle. Three onion are
  not used, they stay in corner at back left. The bread is on the board, half of
  loaf, and the knife for bread also on board. Bottle of olive oil, is almost finish.
  Two lemon near front, one of them is cut in half.
requests:
  - text: the soup
    targets: [pot-1]
  - text: the bread knife
    targets: [knife-1]
  - text: an onion
    targets: [onion-1, onion-2, onion-3]
  - text: the whole lemon
    targets: [lemon-1]
  - text: a lemon
    targets: [lemon-1, lemon-2]
  - text: the ladle
    targets: [ladle-1]
  - text: pass me a fork
    targets: []
objects:
  - {id: pot-1, category: pot, size: big, contents: vegetable soup, state: hot, position: [0.0, 0.45, 0.10]}
  - {id: lid-1, category: lid, rests_on: pot-1, position: [0.0, 0.45, 0.205]}
  - {id: spoon-1, category: spoon, material: wooden, position: [0.20, 0.45, 0.01]}
  - {id: ladle-1, category: ladle, position: [0.25, 0.52, 0.02]}
  - {id: onion-1, category: onion, position: [-0.52, 0.72, 0.04]}
  - {id: onion-2, category: onion, position: [-0.45, 0.74, 0.04]}
  - {id: onion-3, category: onion, position: [-0.48, 0.67, 0.04]}
  - {id: board-1, category: board, position: [0.35, 0.25, 0.01]}
  - {id: bread-1, category: bread, state: half loaf, rests_on: board-1, position: [0.32, 0.27, 0.06]}
  - {id: knife-1, category: knife, kind: bread, rests_on: board-1, position: [0.40, 0.20, 0.025]}
  - {id: bottle-1, category: bottle, contents: olive oil, state: almost finished, position: [-0.20, 0.55, 0.12]}
  - {id: lemon-1, category: lemon, position: [-0.15, 0.12, 0.035]}
  - {id: lemon-2, category: lemon, state: cut in half, position: [-0.05, 0.12, 0.02]}
