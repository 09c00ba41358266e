name: r6b-non-native-living-room
batch: "reading-r6b"
style: "non-native"
description: >
  Is small table for tea in living room. In middle there is teapot, white with
  blue flowers, and four cups around of him, but only three of them have saucer.
  The cup without saucer is this one near to me. Sugar bowl is on left of teapot
  with sugar cubes inside, and little spoons two next to it. On right is plate
  with five biscuits, chocolate ones, my mother make them.
requests:
  - text: the cup without a saucer
    targets: [cup-1]
  - text: a cup
    targets: [cup-1, cup-2, cup-3, cup-4]
  - text: a biscuit
    targets: [biscuit-1, biscuit-2, biscuit-3, biscuit-4, biscuit-5]
  - text: the sugar
    targets: [sugarbowl-1]
  - text: a saucer
    targets: [saucer-1, saucer-2, saucer-3]
  - text: pass the teapot
    targets: [teapot-1]
objects:
  - id: teapot-1
    category: teapot
    position: [0.00, 0.35, 0.08]
    color: white
    pattern: blue flowers
  - id: cup-1
    category: cup
    position: [0.00, 0.12, 0.04]
  - id: saucer-1
    category: saucer
    position: [-0.18, 0.35, 0.01]
  - id: cup-2
    category: cup
    position: [-0.18, 0.35, 0.05]
    rests_on: saucer-1
  - id: saucer-2
    category: saucer
    position: [0.00, 0.58, 0.01]
  - id: cup-3
    category: cup
    position: [0.00, 0.58, 0.05]
    rests_on: saucer-2
  - id: saucer-3
    category: saucer
    position: [0.18, 0.35, 0.01]
  - id: cup-4
    category: cup
    position: [0.18, 0.35, 0.05]
    rests_on: saucer-3
  - id: sugarbowl-1
    category: sugar bowl
    position: [-0.32, 0.40, 0.04]
    contents: sugar cubes
  - id: spoon-1
    category: spoon
    position: [-0.34, 0.25, 0.005]
    size: little
  - id: spoon-2
    category: spoon
    position: [-0.30, 0.25, 0.005]
    size: little
  - id: plate-1
    category: plate
    position: [0.35, 0.30, 0.01]
  - id: biscuit-1
    category: biscuit
    position: [0.32, 0.28, 0.02]
    rests_on: plate-1
    flavor: chocolate
  - id: biscuit-2
    category: biscuit
    position: [0.38, 0.28, 0.02]
    rests_on: plate-1
    flavor: chocolate
  - id: biscuit-3
    category: biscuit
    position: [0.35, 0.33, 0.02]
    rests_on: plate-1
    flavor: chocolate
  - id: biscuit-4
    category: biscuit
    position: [0.31, 0.34, 0.02]
    rests_on: plate-1
    flavor: chocolate
  - id: biscuit-5
    category: biscuit
    position: [0.39, 0.33, 0.02]
    rests_on: plate-1
    flavor: chocolate
