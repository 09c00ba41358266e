name: r5a-non-native-bakery
batch: "reading-r5a"
style: "non-native"
description: >
  On the counter of bakery there is three breads, two is baguette and one is
  round one. Also a tray with croissants on it, I count six of them. The knife
  for the bread is there too, big one with black handle. Two paper bag, one is
  folded and other one not. And there is box for cake, white, with ribbon on
  it, but is empty, the cake is sold already.
requests:
  - text: a baguette please
    targets: [bread-1, bread-2]
  - text: the round bread
    targets: [bread-3]
  - text: give me one croissant
    targets: [croissant-1, croissant-2, croissant-3, croissant-4, croissant-5, croissant-6]
  - text: the bread knife
    targets: [knife-1]
  - text: the cake box
    targets: [box-1]
  - text: the folded paper bag
    targets: [bag-1]
objects:
  - {id: bread-1, category: bread, position: [-0.45, 0.40, 0.04], kind: baguette}
  - {id: bread-2, category: bread, position: [-0.45, 0.50, 0.04], kind: baguette}
  - {id: bread-3, category: bread, position: [-0.20, 0.45, 0.06], shape: round}
  - {id: tray-1, category: tray, position: [0.15, 0.40, 0.01]}
  - {id: croissant-1, category: croissant, position: [0.05, 0.35, 0.04], rests_on: tray-1}
  - {id: croissant-2, category: croissant, position: [0.15, 0.35, 0.04], rests_on: tray-1}
  - {id: croissant-3, category: croissant, position: [0.25, 0.35, 0.04], rests_on: tray-1}
  - {id: croissant-4, category: croissant, position: [0.05, 0.45, 0.04], rests_on: tray-1}
  - {id: croissant-5, category: croissant, position: [0.15, 0.45, 0.04], rests_on: tray-1}
  - {id: croissant-6, category: croissant, position: [0.25, 0.45, 0.04], rests_on: tray-1}
  - {id: knife-1, category: knife, position: [-0.20, 0.15, 0.01], kind: bread, color: black}
  - {id: bag-1, category: paper bag, position: [0.45, 0.15, 0.005], state: folded}
  - {id: bag-2, category: paper bag, position: [0.45, 0.30, 0.03]}
  - {id: box-1, category: box, position: [0.45, 0.60, 0.06], kind: cake, color: white, decoration: ribbon, state: empty}
