name: "r3b-containers-craft-table"
style: "containers"
batch: "reading-r3b"
description: >
  On the craft table: a shoebox with two glue sticks and a pair of scissors
  inside, and its lid lying off to the side next to it. A jam jar full of
  buttons. A mug holding four paintbrushes. And a plastic tray with the paint
  palette sitting on it.
requests:
  - text: "a glue stick"
    targets: ["glue-1", "glue-2"]
  - text: "hand me a paintbrush"
    targets: ["brush-1", "brush-2", "brush-3", "brush-4"]
  - text: "the scissors"
    targets: ["scissors-1"]
  - text: "the jar of buttons"
    targets: ["jar-1"]
  - text: "the palette"
    targets: ["palette-1"]
objects:
  - id: "box-1"
    category: "box"
    position: [-0.35, 0.4, 0.06]
    kind: "shoe"
  - id: "glue-1"
    category: "glue stick"
    position: [-0.4, 0.4, 0.03]
    in: "box-1"
  - id: "glue-2"
    category: "glue stick"
    position: [-0.36, 0.4, 0.03]
    in: "box-1"
  - id: "scissors-1"
    category: "scissors"
    position: [-0.3, 0.4, 0.02]
    in: "box-1"
  - id: "lid-1"
    category: "lid"
    position: [-0.35, 0.15, 0.01]
  - id: "jar-1"
    category: "jar"
    position: [-0.05, 0.5, 0.06]
    kind: "jam"
    contents: "buttons"
  - id: "mug-1"
    category: "mug"
    position: [0.15, 0.5, 0.05]
  - id: "brush-1"
    category: "paintbrush"
    position: [0.14, 0.49, 0.1]
    in: "mug-1"
  - id: "brush-2"
    category: "paintbrush"
    position: [0.16, 0.49, 0.1]
    in: "mug-1"
  - id: "brush-3"
    category: "paintbrush"
    position: [0.14, 0.51, 0.1]
    in: "mug-1"
  - id: "brush-4"
    category: "paintbrush"
    position: [0.16, 0.51, 0.1]
    in: "mug-1"
  - id: "tray-1"
    category: "tray"
    position: [0.35, 0.25, 0.01]
    material: "plastic"
  - id: "palette-1"
    category: "palette"
    position: [0.35, 0.25, 0.025]
    rests_on: "tray-1"
