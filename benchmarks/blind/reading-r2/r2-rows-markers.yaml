name: "r2-rows-markers"
batch: "reading-r2"
style: "rows-grids"
description: "Twelve markers lined up in one row across the desk, left to right by colour: red, orange, yellow, green, blue, purple, and then the same six colours again. The second six are the fine tip ones. A whiteboard eraser sits in front of the row, and there's a mug in the back left corner."
requests:
  - text: "the second green marker"
    targets: ["marker-10"]
  - text: "a blue marker"
    targets: ["marker-05", "marker-11"]
  - text: "the fine tip red one"
    targets: ["marker-07"]
  - text: "the eraser"
    targets: ["eraser-1"]
objects:
  - id: "marker-01"
    category: "marker"
    position: [-0.44, 0.4, 0.008]
    color: "red"
  - id: "marker-02"
    category: "marker"
    position: [-0.36, 0.4, 0.008]
    color: "orange"
  - id: "marker-03"
    category: "marker"
    position: [-0.28, 0.4, 0.008]
    color: "yellow"
  - id: "marker-04"
    category: "marker"
    position: [-0.2, 0.4, 0.008]
    color: "green"
  - id: "marker-05"
    category: "marker"
    position: [-0.12, 0.4, 0.008]
    color: "blue"
  - id: "marker-06"
    category: "marker"
    position: [-0.04, 0.4, 0.008]
    color: "purple"
  - id: "marker-07"
    category: "marker"
    position: [0.04, 0.4, 0.008]
    color: "red"
    kind: "fine tip"
  - id: "marker-08"
    category: "marker"
    position: [0.12, 0.4, 0.008]
    color: "orange"
    kind: "fine tip"
  - id: "marker-09"
    category: "marker"
    position: [0.2, 0.4, 0.008]
    color: "yellow"
    kind: "fine tip"
  - id: "marker-10"
    category: "marker"
    position: [0.28, 0.4, 0.008]
    color: "green"
    kind: "fine tip"
  - id: "marker-11"
    category: "marker"
    position: [0.36, 0.4, 0.008]
    color: "blue"
    kind: "fine tip"
  - id: "marker-12"
    category: "marker"
    position: [0.44, 0.4, 0.008]
    color: "purple"
    kind: "fine tip"
  - id: "eraser-1"
    category: "whiteboard eraser"
    position: [0.0, 0.22, 0.02]
  - id: "mug-1"
    category: "mug"
    position: [-0.45, 0.75, 0.05]
