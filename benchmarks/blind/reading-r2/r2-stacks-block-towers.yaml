name: "r2-stacks-block-towers"
batch: "reading-r2"
style: "stacks-piles"
description: "Wooden blocks all over the play table. At the back there are three towers in a row. The left tower is five blocks: from the bottom up, red, white, red, blue, red. The middle tower is four blocks, all yellow. The right one is only two high, a green block with a purple block on it. In front of the middle tower is a little pyramid of six more blocks - three orange ones along the bottom, two green ones on those, and one white block on the very top. A toy giraffe is watching the whole thing from the back right corner."
requests:
  - text: "the blue block"
    targets: ["tl-4"]
  - text: "a yellow block"
    targets: ["tm-1", "tm-2", "tm-3", "tm-4"]
  - text: "the block on top of the left tower"
    targets: ["tl-5"]
  - text: "the white block"
    targets: ["tl-2", "py-31"]
objects:
  - id: "tl-1"
    category: "block"
    position: [-0.2, 0.55, 0.025]
    material: "wood"
    color: "red"
  - id: "tl-2"
    category: "block"
    position: [-0.2, 0.55, 0.075]
    rests_on: "tl-1"
    material: "wood"
    color: "white"
  - id: "tl-3"
    category: "block"
    position: [-0.2, 0.55, 0.125]
    rests_on: "tl-2"
    material: "wood"
    color: "red"
  - id: "tl-4"
    category: "block"
    position: [-0.2, 0.55, 0.175]
    rests_on: "tl-3"
    material: "wood"
    color: "blue"
  - id: "tl-5"
    category: "block"
    position: [-0.2, 0.55, 0.225]
    rests_on: "tl-4"
    material: "wood"
    color: "red"
  - id: "tm-1"
    category: "block"
    position: [0.0, 0.55, 0.025]
    material: "wood"
    color: "yellow"
  - id: "tm-2"
    category: "block"
    position: [0.0, 0.55, 0.075]
    rests_on: "tm-1"
    material: "wood"
    color: "yellow"
  - id: "tm-3"
    category: "block"
    position: [0.0, 0.55, 0.125]
    rests_on: "tm-2"
    material: "wood"
    color: "yellow"
  - id: "tm-4"
    category: "block"
    position: [0.0, 0.55, 0.175]
    rests_on: "tm-3"
    material: "wood"
    color: "yellow"
  - id: "tr-1"
    category: "block"
    position: [0.2, 0.55, 0.025]
    material: "wood"
    color: "green"
  - id: "tr-2"
    category: "block"
    position: [0.2, 0.55, 0.075]
    rests_on: "tr-1"
    material: "wood"
    color: "purple"
  - id: "py-11"
    category: "block"
    position: [-0.05, 0.3, 0.025]
    color: "orange"
    material: "wood"
  - id: "py-12"
    category: "block"
    position: [0.0, 0.3, 0.025]
    color: "orange"
    material: "wood"
  - id: "py-13"
    category: "block"
    position: [0.05, 0.3, 0.025]
    color: "orange"
    material: "wood"
  - id: "py-21"
    category: "block"
    position: [-0.025, 0.3, 0.075]
    rests_on: ["py-11", "py-12"]
    color: "green"
    material: "wood"
  - id: "py-22"
    category: "block"
    position: [0.025, 0.3, 0.075]
    rests_on: ["py-12", "py-13"]
    color: "green"
    material: "wood"
  - id: "py-31"
    category: "block"
    position: [0.0, 0.3, 0.125]
    rests_on: ["py-21", "py-22"]
    color: "white"
    material: "wood"
  - id: "giraffe-1"
    category: "toy giraffe"
    position: [0.42, 0.75, 0.08]
