name: r6b-terse-list-office
batch: "reading-r6b"
style: "terse-list"
description: >
  Stapler. Blue pen, red pen, pencil. Yellow sticky notes. Laptop, closed.
  Coffee cup, half full. Couple of paper clips.
requests:
  - text: something to write with
    targets: [pen-1, pen-2, pencil-1]
  - text: the red pen
    targets: [pen-2]
  - text: my coffee
    targets: [cup-1]
  - text: a paper clip
    targets: [clip-1, clip-2]
  - text: hand me the highlighter
    targets: []
  - text: the post-its
    targets: [notes-1]
objects:
  - id: stapler-1
    category: stapler
    position: [-0.45, 0.35, 0.03]
  - id: pen-1
    category: pen
    position: [-0.20, 0.15, 0.005]
    color: blue
  - id: pen-2
    category: pen
    position: [-0.16, 0.16, 0.005]
    color: red
  - id: pencil-1
    category: pencil
    position: [-0.12, 0.14, 0.005]
  - id: notes-1
    category: sticky notes
    position: [0.35, 0.20, 0.01]
    color: yellow
  - id: laptop-1
    category: laptop
    position: [0.00, 0.40, 0.01]
    state: closed
  - id: cup-1
    category: cup
    position: [0.40, 0.45, 0.05]
    contents: coffee
    state: half full
  - id: clip-1
    category: paper clip
    position: [0.20, 0.10, 0.001]
  - id: clip-2
    category: paper clip
    position: [0.23, 0.08, 0.001]
