name: r12a-typos-cafe
batch: "reading-r12a"
style: "typos"
description: >
  At our cafe table: two coffe cups, one is a latte with a heart drawn in the
  foam and the other an espreso. Theres a plate with a croisant and a half
  eaten mufin on it, the sugar bowl, three sugar packits, one teaspon and my
  laptp.
requests:
  - text: my latte
    targets: [cup-1]
  - text: pass me a coffee
    targets: [cup-1, cup-2]
  - text: the croissant
    targets: [croissant-1]
  - text: a sugar packet
    targets: [packet-1, packet-2, packet-3]
  - text: the plate
    targets: [plate-1]
  - text: the teaspoon
    targets: [spoon-1]
objects:
  - id: cup-1
    category: cup
    position: [-0.2, 0.2, 0.04]
    contents: latte
    pattern: heart
  - id: cup-2
    category: cup
    position: [0.15, 0.2, 0.03]
    contents: espresso
  - id: plate-1
    category: plate
    position: [0.0, 0.4, 0.01]
  - id: croissant-1
    category: croissant
    position: [-0.04, 0.4, 0.03]
    rests_on: plate-1
  - id: muffin-1
    category: muffin
    position: [0.05, 0.41, 0.035]
    rests_on: plate-1
    state: half eaten
  - id: bowl-1
    category: sugar bowl
    position: [0.25, 0.45, 0.04]
  - id: packet-1
    category: sugar packet
    position: [0.28, 0.3, 0.003]
  - id: packet-2
    category: sugar packet
    position: [0.31, 0.31, 0.003]
  - id: packet-3
    category: sugar packet
    position: [0.34, 0.3, 0.003]
  - id: spoon-1
    category: teaspoon
    position: [-0.05, 0.15, 0.005]
  - id: laptop-1
    category: laptop
    position: [-0.35, 0.5, 0.01]
