name: r12a-digits-stationery
batch: "reading-r12a"
style: "digits"
description: >
  Office desk. 4 pencils: 2 sharpened, 2 blunt. 1 eraser. A dozen paper clips
  in a small tin. 3 notebooks, 1 A4 and 2 A5. A pair of scissors.
requests:
  - text: a sharp pencil
    targets: [pencil-1, pencil-2]
  - text: any pencil
    targets: [pencil-1, pencil-2, pencil-3, pencil-4]
  - text: I need a paper clip
    targets: [clip-1, clip-2, clip-3, clip-4, clip-5, clip-6, clip-7, clip-8, clip-9, clip-10, clip-11, clip-12]
  - text: the A4 notebook
    targets: [notebook-1]
  - text: one of the A5 notebooks
    targets: [notebook-2, notebook-3]
  - text: the scissors
    targets: [scissors-1]
objects:
  - id: pencil-1
    category: pencil
    position: [-0.4, 0.1, 0.004]
    state: sharpened
  - id: pencil-2
    category: pencil
    position: [-0.37, 0.1, 0.004]
    state: sharpened
  - id: pencil-3
    category: pencil
    position: [-0.34, 0.1, 0.004]
    state: blunt
  - id: pencil-4
    category: pencil
    position: [-0.31, 0.1, 0.004]
    state: blunt
  - id: eraser-1
    category: eraser
    position: [-0.2, 0.12, 0.006]
  - id: tin-1
    category: tin
    position: [0.05, 0.5, 0.015]
  - id: clip-1
    category: paper clip
    position: [0.034, 0.5, 0.01]
    in: tin-1
  - id: clip-2
    category: paper clip
    position: [0.038, 0.5, 0.01]
    in: tin-1
  - id: clip-3
    category: paper clip
    position: [0.042, 0.5, 0.01]
    in: tin-1
  - id: clip-4
    category: paper clip
    position: [0.046, 0.5, 0.01]
    in: tin-1
  - id: clip-5
    category: paper clip
    position: [0.05, 0.5, 0.01]
    in: tin-1
  - id: clip-6
    category: paper clip
    position: [0.054, 0.5, 0.01]
    in: tin-1
  - id: clip-7
    category: paper clip
    position: [0.058, 0.5, 0.01]
    in: tin-1
  - id: clip-8
    category: paper clip
    position: [0.062, 0.5, 0.01]
    in: tin-1
  - id: clip-9
    category: paper clip
    position: [0.066, 0.5, 0.01]
    in: tin-1
  - id: clip-10
    category: paper clip
    position: [0.07, 0.5, 0.01]
    in: tin-1
  - id: clip-11
    category: paper clip
    position: [0.074, 0.5, 0.01]
    in: tin-1
  - id: clip-12
    category: paper clip
    position: [0.078, 0.5, 0.01]
    in: tin-1
  - id: notebook-1
    category: notebook
    position: [0.3, 0.4, 0.008]
    format: a4
  - id: notebook-2
    category: notebook
    position: [0.3, 0.15, 0.006]
    format: a5
  - id: notebook-3
    category: notebook
    position: [0.45, 0.15, 0.006]
    format: a5
  - id: scissors-1
    category: scissors
    position: [-0.1, 0.45, 0.008]
