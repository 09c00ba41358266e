name: r10a-typos-kitchen
batch: "reading-r10a"
style: "typos"
description: >
  Kichen table: fruit bowl with for oranges and a banan, cutting bord with half a lemmon on
  it, a knif next to the bord, the teapot (stil hot), two mugs - the spoty one is mine - and
  the suger bowl.
requests:
  - text: an orange
    targets: [orange-1, orange-2, orange-3, orange-4]
  - text: my spotty mug
    targets: [mug-1]
  - text: a mug
    targets: [mug-1, mug-2]
  - text: the lemon
    targets: [lemon-1]
  - text: the teapot, careful
    targets: [teapot-1]
  - text: the milk jug
    targets: []
  - text: sugar please
    targets: [sugarbowl-1]
objects:
  - id: bowl-1
    category: fruit bowl
    position: [-0.35, 0.55, 0.05]
  - id: orange-1
    category: orange
    position: [-0.39, 0.53, 0.06]
    in: bowl-1
  - id: orange-2
    category: orange
    position: [-0.31, 0.53, 0.06]
    in: bowl-1
  - id: orange-3
    category: orange
    position: [-0.39, 0.58, 0.06]
    in: bowl-1
  - id: orange-4
    category: orange
    position: [-0.31, 0.58, 0.06]
    in: bowl-1
  - id: banana-1
    category: banana
    position: [-0.35, 0.55, 0.11]
    in: bowl-1
  - id: board-1
    category: cutting board
    position: [0.0, 0.2, 0.01]
  - id: lemon-1
    category: lemon
    position: [0.0, 0.2, 0.04]
    rests_on: board-1
    state: half
  - id: knife-1
    category: knife
    position: [0.18, 0.2, 0.005]
  - id: teapot-1
    category: teapot
    position: [0.1, 0.55, 0.08]
    state: hot
  - id: mug-1
    category: mug
    position: [0.3, 0.35, 0.05]
    pattern: spotty
    owner: me
  - id: mug-2
    category: mug
    position: [0.4, 0.35, 0.05]
  - id: sugarbowl-1
    category: sugar bowl
    position: [0.4, 0.6, 0.04]
