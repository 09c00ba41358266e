name: "r2-stacks-craft-fabric"
batch: "reading-r2"
style: "stacks-piles"
description: "Craft table. On the left, a pile of six fabric squares, from the bottom up: red, white, red, white, blue, blue. To the right of that pile, a tower of four spools of ribbon, the biggest at the bottom and each one smaller going up: pink, pink, silver, gold. Behind both of them is a stack of two sewing boxes, the wicker one sitting on the plastic one, and a pincushion on top of the wicker box."
requests:
  - text: "a blue square of fabric"
    targets: ["fab-5", "fab-6"]
  - text: "the gold ribbon"
    targets: ["sp-4"]
  - text: "the plastic sewing box"
    targets: ["sbox-1"]
  - text: "the pincushion"
    targets: ["pin-1"]
objects:
  - id: "fab-1"
    category: "fabric square"
    position: [-0.28, 0.3, 0.0015]
    color: "red"
  - id: "fab-2"
    category: "fabric square"
    position: [-0.28, 0.3, 0.0045]
    rests_on: "fab-1"
    color: "white"
  - id: "fab-3"
    category: "fabric square"
    position: [-0.28, 0.3, 0.0075]
    rests_on: "fab-2"
    color: "red"
  - id: "fab-4"
    category: "fabric square"
    position: [-0.28, 0.3, 0.0105]
    rests_on: "fab-3"
    color: "white"
  - id: "fab-5"
    category: "fabric square"
    position: [-0.28, 0.3, 0.0135]
    rests_on: "fab-4"
    color: "blue"
  - id: "fab-6"
    category: "fabric square"
    position: [-0.28, 0.3, 0.0165]
    rests_on: "fab-5"
    color: "blue"
  - id: "sp-1"
    category: "spool"
    position: [0.0, 0.3, 0.015]
    contents: "ribbon"
    color: "pink"
    size: 4
  - id: "sp-2"
    category: "spool"
    position: [0.0, 0.3, 0.045]
    rests_on: "sp-1"
    contents: "ribbon"
    color: "pink"
    size: 3
  - id: "sp-3"
    category: "spool"
    position: [0.0, 0.3, 0.075]
    rests_on: "sp-2"
    contents: "ribbon"
    color: "silver"
    size: 2
  - id: "sp-4"
    category: "spool"
    position: [0.0, 0.3, 0.105]
    rests_on: "sp-3"
    contents: "ribbon"
    color: "gold"
    size: 1
  - id: "sbox-1"
    category: "sewing box"
    position: [-0.12, 0.62, 0.05]
    material: "plastic"
  - id: "sbox-2"
    category: "sewing box"
    position: [-0.12, 0.62, 0.15]
    rests_on: "sbox-1"
    material: "wicker"
  - id: "pin-1"
    category: "pincushion"
    position: [-0.12, 0.62, 0.225]
    rests_on: "sbox-2"
