name: "r3a-stacks-piles-blocks"
style: "stacks-piles"
batch: "reading-r3a"
description: >
  Playroom table. My son built a tower of five wooden blocks: from the bottom up
  it's red, orange, yellow, green, blue. Next to it on the right there's a
  smaller tower of just two, a purple block with a white one on top. His toy car
  is parked in front of the big tower.
requests:
  - text: "the green block"
    targets: ["block-4"]
  - text: "the block on top of the purple one"
    targets: ["block-7"]
  - text: "the bottom block of the tall tower"
    targets: ["block-1"]
  - text: "his car"
    targets: ["car-1"]
  - text: "the top block of the big tower"
    targets: ["block-5"]
objects:
  - id: "block-1"
    category: "block"
    position: [-0.100, 0.500, 0.025]
    color: "red"
    material: "wooden"
    rests_on: "table"
  - id: "block-2"
    category: "block"
    position: [-0.100, 0.500, 0.075]
    color: "orange"
    material: "wooden"
    rests_on: "block-1"
  - id: "block-3"
    category: "block"
    position: [-0.100, 0.500, 0.125]
    color: "yellow"
    material: "wooden"
    rests_on: "block-2"
  - id: "block-4"
    category: "block"
    position: [-0.100, 0.500, 0.175]
    color: "green"
    material: "wooden"
    rests_on: "block-3"
  - id: "block-5"
    category: "block"
    position: [-0.100, 0.500, 0.225]
    color: "blue"
    material: "wooden"
    rests_on: "block-4"
  - id: "block-6"
    category: "block"
    position: [0.150, 0.500, 0.025]
    color: "purple"
  - id: "block-7"
    category: "block"
    position: [0.150, 0.500, 0.075]
    color: "white"
    rests_on: "block-6"
  - id: "car-1"
    category: "toy car"
    position: [-0.100, 0.250, 0.020]
