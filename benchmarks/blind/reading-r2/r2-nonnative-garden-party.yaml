name: "r2-nonnative-garden-party"
batch: "reading-r2"
style: "non-native"
description: "On garden table we have make a little party for the kids. There is six cups from paper in a line, all of them red except the last one on right, this one is blue. Behind of the cups stay a big bottle of lemonade and a bowl with chips. On left of everything is a cake in a box, the box is closed. In front on the right corner lie the balloons, three, not yet blown."
requests:
  - text: "the blue cup"
    targets: ["cup-6"]
  - text: "a red cup"
    targets: ["cup-1", "cup-2", "cup-3", "cup-4", "cup-5"]
  - text: "the cake"
    targets: ["cake-1"]
  - text: "something to drink"
    targets: ["bottle-1"]
objects:
  - id: "cup-1"
    category: "cup"
    position: [-0.2, 0.35, 0.05]
    material: "paper"
    color: "red"
  - id: "cup-2"
    category: "cup"
    position: [-0.11, 0.35, 0.05]
    material: "paper"
    color: "red"
  - id: "cup-3"
    category: "cup"
    position: [-0.02, 0.35, 0.05]
    material: "paper"
    color: "red"
  - id: "cup-4"
    category: "cup"
    position: [0.07, 0.35, 0.05]
    material: "paper"
    color: "red"
  - id: "cup-5"
    category: "cup"
    position: [0.16, 0.35, 0.05]
    material: "paper"
    color: "red"
  - id: "cup-6"
    category: "cup"
    position: [0.25, 0.35, 0.05]
    material: "paper"
    color: "blue"
  - id: "bottle-1"
    category: "bottle"
    position: [0.0, 0.6, 0.15]
    contents: "lemonade"
  - id: "bowl-1"
    category: "bowl"
    position: [0.16, 0.6, 0.04]
    contents: "chip"
  - id: "box-1"
    category: "box"
    position: [-0.45, 0.4, 0.06]
    state: "closed"
  - id: "cake-1"
    category: "cake"
    position: [-0.45, 0.4, 0.05]
    in: "box-1"
  - id: "balloon-1"
    category: "balloon"
    position: [0.44, 0.1, 0.005]
    state: "uninflated"
  - id: "balloon-2"
    category: "balloon"
    position: [0.5, 0.12, 0.005]
    state: "uninflated"
  - id: "balloon-3"
    category: "balloon"
    position: [0.47, 0.16, 0.005]
    state: "uninflated"
