name: mug-row
description: >
  Six mugs stand in a row from left to right: a small red mug, a large white mug, a small
  blue mug, a large red mug, a large white mug and a small blue mug.
requests:
  - text: bring me a mug
    targets: [mug-1, mug-2, mug-3, mug-4, mug-5, mug-6]
  - text: bring me a red mug
    targets: [mug-1, mug-4]
  - text: the large white mug
    targets: [mug-2, mug-5]
objects:
  - {id: mug-1, category: mug, position: [-0.25, 0.4, 0.05], color: red, size: 1}
  - {id: mug-2, category: mug, position: [-0.15, 0.4, 0.05], color: white, size: 2}
  - {id: mug-3, category: mug, position: [-0.05, 0.4, 0.05], color: blue, size: 1}
  - {id: mug-4, category: mug, position: [0.05, 0.4, 0.05], color: red, size: 2}
  - {id: mug-5, category: mug, position: [0.15, 0.4, 0.05], color: white, size: 2}
  - {id: mug-6, category: mug, position: [0.25, 0.4, 0.05], color: blue, size: 1}
