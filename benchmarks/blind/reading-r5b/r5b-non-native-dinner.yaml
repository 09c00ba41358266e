name: r5b-non-native-dinner
batch: "reading-r5b"
style: "non-native"
description: >
  For dinner the table is prepare like this. In the middle stand big pot with
  soup, the lid is on him. Around it are four plates, white, one of them is more
  small, it is for the child. Every place has spoon near the plate. Bread is in
  basket, three pieces. Bottle of red wine, is already open, and two glass next
  to bottle.
requests:
  - text: the soup pot
    targets: [pot-1]
  - text: the small plate
    targets: [plate-4]
  - text: a piece of bread
    targets: [bread-1, bread-2, bread-3]
  - text: a spoon
    targets: [spoon-1, spoon-2, spoon-3, spoon-4]
  - text: the wine
    targets: [bottle-1]
  - text: a glass
    targets: [glass-1, glass-2]
  - text: a white plate
    targets: [plate-1, plate-2, plate-3, plate-4]
objects:
  - {id: pot-1, category: pot, position: [0.00, 0.50, 0.10], size: big, contents: soup}
  - {id: lid-1, category: lid, position: [0.00, 0.50, 0.21], rests_on: pot-1}
  - {id: plate-1, category: plate, position: [-0.50, 0.50, 0.01], color: white, size: 2}
  - {id: plate-2, category: plate, position: [0.00, 0.15, 0.01], color: white, size: 2}
  - {id: plate-3, category: plate, position: [0.50, 0.50, 0.01], color: white, size: 2}
  - {id: plate-4, category: plate, position: [0.00, 0.85, 0.01], color: white, size: 1}
  - {id: spoon-1, category: spoon, position: [-0.50, 0.35, 0.01]}
  - {id: spoon-2, category: spoon, position: [0.15, 0.15, 0.01]}
  - {id: spoon-3, category: spoon, position: [0.50, 0.65, 0.01]}
  - {id: spoon-4, category: spoon, position: [-0.12, 0.85, 0.01]}
  - {id: basket-1, category: basket, position: [-0.25, 0.60, 0.04]}
  - {id: bread-1, category: bread, position: [-0.27, 0.59, 0.05], in: basket-1}
  - {id: bread-2, category: bread, position: [-0.23, 0.60, 0.05], in: basket-1}
  - {id: bread-3, category: bread, position: [-0.25, 0.62, 0.06], in: basket-1}
  - {id: bottle-1, category: bottle, position: [0.25, 0.65, 0.15], contents: red wine, state: open}
  - {id: glass-1, category: glass, position: [0.32, 0.62, 0.07]}
  - {id: glass-2, category: glass, position: [0.32, 0.70, 0.07]}
