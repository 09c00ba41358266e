name: "r3b-child-toy-table"
style: "child"
batch: "reading-r3b"
description: >
  this is my table!! theres my dinosaurs, a big green t-rex and a little green
  one thats his baby and a purple one but his tail fell off. and theres my cup
  with apple juice dont spill it. and i made a tower with blocks, red at the
  bottom then blue then yellow on the top, its the tallest tower ever. and my
  sparkly sticker.
requests:
  - text: "give me the baby dinosaur"
    targets: ["dino-2"]
  - text: "i want the red block"
    targets: ["block-1"]
  - text: "my juice"
    targets: ["cup-1"]
  - text: "the one with no tail"
    targets: ["dino-3"]
  - text: "the block on the very top"
    targets: ["block-3"]
objects:
  - id: "dino-1"
    category: "dinosaur"
    position: [-0.3, 0.4, 0.06]
    kind: "t-rex"
    color: "green"
    size: 2
  - id: "dino-2"
    category: "dinosaur"
    position: [-0.2, 0.35, 0.03]
    color: "green"
    size: 1
  - id: "dino-3"
    category: "dinosaur"
    position: [-0.05, 0.45, 0.04]
    color: "purple"
    state: "broken"
  - id: "cup-1"
    category: "cup"
    position: [0.1, 0.2, 0.05]
    contents: "apple juice"
  - id: "block-1"
    category: "block"
    position: [0.3, 0.5, 0.02]
    color: "red"
  - id: "block-2"
    category: "block"
    position: [0.3, 0.5, 0.06]
    rests_on: "block-1"
    color: "blue"
  - id: "block-3"
    category: "block"
    position: [0.3, 0.5, 0.1]
    rests_on: "block-2"
    color: "yellow"
  - id: "sticker-1"
    category: "sticker"
    position: [0.0, 0.6, 0.001]
    pattern: "sparkly"
