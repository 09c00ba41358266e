name: r9a-rows-grids-labtubes
batch: "reading-r9a"
style: "rows-grids"
description: >
  On the lab bench, a line of sample vials, eight in a row. Caps from left to right: yellow, yellow,
  yellow, green, green, purple, purple, purple. The fifth vial is labelled. Behind the row sits a
  marker and a notebook, the marker on the left.
requests:
  - text: a green-capped vial
    targets: [vial-4, vial-5]
  - text: the labelled vial
    targets: [vial-5]
  - text: the last purple one
    targets: [vial-8]
  - text: the first vial
    targets: [vial-1]
  - text: a vial with a yellow cap
    targets: [vial-1, vial-2, vial-3]
  - text: the marker
    targets: [marker-1]
objects:
  - id: vial-1
    category: vial
    position: [-0.35, 0.15, 0.03]
    cap: yellow
  - id: vial-2
    category: vial
    position: [-0.25, 0.15, 0.03]
    cap: yellow
  - id: vial-3
    category: vial
    position: [-0.15, 0.15, 0.03]
    cap: yellow
  - id: vial-4
    category: vial
    position: [-0.05, 0.15, 0.03]
    cap: green
  - id: vial-5
    category: vial
    position: [0.05, 0.15, 0.03]
    cap: green
    state: labelled
  - id: vial-6
    category: vial
    position: [0.15, 0.15, 0.03]
    cap: purple
  - id: vial-7
    category: vial
    position: [0.25, 0.15, 0.03]
    cap: purple
  - id: vial-8
    category: vial
    position: [0.35, 0.15, 0.03]
    cap: purple
  - id: marker-1
    category: marker
    position: [-0.10, 0.40, 0.01]
  - id: notebook-1
    category: notebook
    position: [0.15, 0.40, 0.01]
