name: r4a-stacks-piles-kitchen
batch: "reading-r4a"
style: "stacks-piles"
description: >
  By the sink there's a stack of four plates; from the bottom up it goes white,
  white, blue, and then a white one with a chipped edge on top. A small glass
  bowl is sitting on the top plate. To the right of that is a second pile, three
  cream-coloured saucers, with a teacup balanced on the top one. Further right
  there's a frying pan with a spatula lying across it.
requests:
  - text: "the blue plate"
    targets: [plate-3]
  - text: "the chipped plate"
    targets: [plate-4]
  - text: "a white plate"
    targets: [plate-1, plate-2, plate-4]
  - text: "the bottom saucer"
    targets: [saucer-1]
  - text: "the teacup"
    targets: [teacup-1]
  - text: "that glass bowl"
    targets: [bowl-1]
  - text: "the frying pan"
    targets: [pan-1]
objects:
  - id: plate-1
    category: plate
    position: [-0.2, 0.4, 0.01]
    color: white
  - id: plate-2
    category: plate
    position: [-0.2, 0.4, 0.025]
    rests_on: plate-1
    color: white
  - id: plate-3
    category: plate
    position: [-0.2, 0.4, 0.04]
    rests_on: plate-2
    color: blue
  - id: plate-4
    category: plate
    position: [-0.2, 0.4, 0.055]
    rests_on: plate-3
    color: white
    state: chipped
  - id: bowl-1
    category: bowl
    position: [-0.2, 0.4, 0.09]
    rests_on: plate-4
    material: glass
  - id: saucer-1
    category: saucer
    position: [0.15, 0.4, 0.008]
    color: cream
  - id: saucer-2
    category: saucer
    position: [0.15, 0.4, 0.02]
    rests_on: saucer-1
    color: cream
  - id: saucer-3
    category: saucer
    position: [0.15, 0.4, 0.032]
    rests_on: saucer-2
    color: cream
  - id: teacup-1
    category: teacup
    position: [0.15, 0.4, 0.07]
    rests_on: saucer-3
  - id: pan-1
    category: frying pan
    position: [0.45, 0.3, 0.02]
  - id: spatula-1
    category: spatula
    position: [0.45, 0.3, 0.045]
    rests_on: pan-1
