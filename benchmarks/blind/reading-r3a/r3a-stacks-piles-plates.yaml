name: "r3a-stacks-piles-plates"
style: "stacks-piles"
batch: "reading-r3a"
description: >
  Once the dishwasher finished I put the plates on the table in two piles of
  four. The left pile is all white. The right pile, from the bottom up, goes
  blue, blue, white, yellow. There's a cereal bowl sitting on top of the left
  pile, and a stack of three saucers just in front of the right pile.
requests:
  - text: "the yellow plate"
    targets: ["plate-8"]
  - text: "the bottom plate of the left pile"
    targets: ["plate-1"]
  - text: "a blue plate"
    targets: ["plate-5", "plate-6"]
  - text: "the bowl"
    targets: ["bowl-1"]
  - text: "a white plate"
    targets: ["plate-1", "plate-2", "plate-3", "plate-4", "plate-7"]
objects:
  - id: "plate-1"
    category: "plate"
    position: [-0.250, 0.450, 0.010]
    color: "white"
    rests_on: "table"
  - id: "plate-2"
    category: "plate"
    position: [-0.250, 0.450, 0.030]
    color: "white"
    rests_on: "plate-1"
  - id: "plate-3"
    category: "plate"
    position: [-0.250, 0.450, 0.050]
    color: "white"
    rests_on: "plate-2"
  - id: "plate-4"
    category: "plate"
    position: [-0.250, 0.450, 0.070]
    color: "white"
    rests_on: "plate-3"
  - id: "bowl-1"
    category: "bowl"
    position: [-0.250, 0.450, 0.110]
    rests_on: "plate-4"
    kind: "cereal"
  - id: "plate-5"
    category: "plate"
    position: [0.250, 0.450, 0.010]
    color: "blue"
    rests_on: "table"
  - id: "plate-6"
    category: "plate"
    position: [0.250, 0.450, 0.030]
    color: "blue"
    rests_on: "plate-5"
  - id: "plate-7"
    category: "plate"
    position: [0.250, 0.450, 0.050]
    color: "white"
    rests_on: "plate-6"
  - id: "plate-8"
    category: "plate"
    position: [0.250, 0.450, 0.070]
    color: "yellow"
    rests_on: "plate-7"
  - id: "saucer-1"
    category: "saucer"
    position: [0.250, 0.200, 0.005]
    rests_on: "table"
  - id: "saucer-2"
    category: "saucer"
    position: [0.250, 0.200, 0.017]
    rests_on: "saucer-1"
  - id: "saucer-3"
    category: "saucer"
    position: [0.250, 0.200, 0.029]
    rests_on: "saucer-2"
