name: four-cups
description: >
  Four cups stand in a row on the table. Two of them are blue and two are green,
  and each cup has a different size.
requests:
  - text: bring me a cup
    targets: [cup-1, cup-2, cup-3, cup-4]
  - text: bring me the larger blue cup
    targets: [cup-3]
objects:
  - {id: cup-1, category: cup, position: [-0.15, 0.40, 0.05], color: blue, size: 1}
  - {id: cup-2, category: cup, position: [-0.05, 0.40, 0.05], color: green, size: 4}
  - {id: cup-3, category: cup, position: [0.05, 0.40, 0.05], color: blue, size: 3}
  - {id: cup-4, category: cup, position: [0.15, 0.40, 0.05], color: green, size: 2}
