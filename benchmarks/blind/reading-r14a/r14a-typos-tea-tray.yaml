name: r14a-typos-tea-tray
batch: "reading-r14a"
style: "typos"
description: >
  Theres a cofee mug on the left, its blue, and a tea pot next to it. Two
  spoons on a sacuer infront of the teapot. A plate of biscuts in teh middle
  and a milk jug thats nearly emtpy. Sugar bowl at the back with its lid on.
requests:
  - text: the mug
    targets: [mug-1]
  - text: a spoon
    targets: [spoon-1, spoon-2]
  - text: can you pass the sugar
    targets: [bowl-1]
  - text: biscuits!
    targets: [plate-1]
  - text: the saucer
    targets: [saucer-1]
  - text: the milk
    targets: [jug-1]
objects:
  - id: mug-1
    category: mug
    position: [-0.40, 0.30, 0.05]
    color: blue
    kind: coffee
  - id: teapot-1
    category: teapot
    position: [-0.22, 0.32, 0.08]
  - id: saucer-1
    category: saucer
    position: [-0.22, 0.15, 0.008]
  - id: spoon-1
    category: spoon
    position: [-0.24, 0.15, 0.02]
    rests_on: saucer-1
  - id: spoon-2
    category: spoon
    position: [-0.20, 0.15, 0.02]
    rests_on: saucer-1
  - id: plate-1
    category: plate
    position: [0.0, 0.30, 0.015]
    contents: biscuits
  - id: jug-1
    category: milk jug
    position: [0.25, 0.25, 0.05]
    state: nearly empty
  - id: bowl-1
    category: sugar bowl
    position: [0.05, 0.60, 0.04]
  - id: lid-1
    category: lid
    position: [0.05, 0.60, 0.085]
    rests_on: bowl-1
