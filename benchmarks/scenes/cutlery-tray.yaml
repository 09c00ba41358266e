name: cutlery-tray
description: >
  Cutlery lies in three rows: three forks at the front, three knives in the middle row and
  three spoons at the back. In each row the two left pieces are steel and the right one is
  wood.
requests:
  - text: hand me a spoon
    targets: [spoon-1, spoon-2, spoon-3]
  - text: a wooden knife
    targets: [knife-3]
  - text: give me something made of steel
    targets: [fork-1, fork-2, knife-1, knife-2, spoon-1, spoon-2]
objects:
  - {id: fork-1, category: fork, position: [-0.06, 0.35, 0.01], material: steel}
  - {id: fork-2, category: fork, position: [0.0, 0.35, 0.01], material: steel}
  - {id: fork-3, category: fork, position: [0.06, 0.35, 0.01], material: wood}
  - {id: knife-1, category: knife, position: [-0.06, 0.43, 0.01], material: steel}
  - {id: knife-2, category: knife, position: [0.0, 0.43, 0.01], material: steel}
  - {id: knife-3, category: knife, position: [0.06, 0.43, 0.01], material: wood}
  - {id: spoon-1, category: spoon, position: [-0.06, 0.51, 0.01], material: steel}
  - {id: spoon-2, category: spoon, position: [0.0, 0.51, 0.01], material: steel}
  - {id: spoon-3, category: spoon, position: [0.06, 0.51, 0.01], material: wood}
