name: r14a-digits-homework-desk
batch: "reading-r14a"
style: "digits"
description: >
  Homework desk. 10 pencils standing in a pencil cup at the back left. 3
  highlighters lined up in front of it: yellow, green, pink. A couple of
  erasers, 1 ruler (30cm) along the front edge, and a pair of scissors on the
  right.
requests:
  - text: a highlighter
    targets: [highlighter-1, highlighter-2, highlighter-3]
  - text: the pink highlighter
    targets: [highlighter-3]
  - text: give me a pencil
    targets: [pencil-1, pencil-2, pencil-3, pencil-4, pencil-5, pencil-6, pencil-7, pencil-8, pencil-9, pencil-10]
  - text: an eraser
    targets: [eraser-1, eraser-2]
  - text: the ruler
    targets: [ruler-1]
  - text: I need a pen
    targets: []
objects:
  - id: cup-1
    category: pencil cup
    position: [-0.40, 0.55, 0.05]
  - id: pencil-1
    category: pencil
    position: [-0.41, 0.54, 0.10]
    in: cup-1
  - id: pencil-2
    category: pencil
    position: [-0.40, 0.54, 0.10]
    in: cup-1
  - id: pencil-3
    category: pencil
    position: [-0.39, 0.54, 0.10]
    in: cup-1
  - id: pencil-4
    category: pencil
    position: [-0.41, 0.55, 0.10]
    in: cup-1
  - id: pencil-5
    category: pencil
    position: [-0.40, 0.55, 0.10]
    in: cup-1
  - id: pencil-6
    category: pencil
    position: [-0.39, 0.55, 0.10]
    in: cup-1
  - id: pencil-7
    category: pencil
    position: [-0.41, 0.56, 0.10]
    in: cup-1
  - id: pencil-8
    category: pencil
    position: [-0.40, 0.56, 0.10]
    in: cup-1
  - id: pencil-9
    category: pencil
    position: [-0.39, 0.56, 0.10]
    in: cup-1
  - id: pencil-10
    category: pencil
    position: [-0.40, 0.57, 0.10]
    in: cup-1
  - id: highlighter-1
    category: highlighter
    position: [-0.45, 0.40, 0.01]
    color: yellow
  - id: highlighter-2
    category: highlighter
    position: [-0.40, 0.40, 0.01]
    color: green
  - id: highlighter-3
    category: highlighter
    position: [-0.35, 0.40, 0.01]
    color: pink
  - id: eraser-1
    category: eraser
    position: [0.0, 0.35, 0.01]
  - id: eraser-2
    category: eraser
    position: [0.06, 0.38, 0.01]
  - id: ruler-1
    category: ruler
    position: [0.0, 0.05, 0.002]
    length: 30cm
  - id: scissors-1
    category: scissors
    position: [0.40, 0.30, 0.006]
