name: "r2-digits-desk-stationery"
batch: "reading-r2"
style: "digits"
description: "On the desk: 4 pencils side by side at the front left, a couple of erasers to the right of them, 1 pencil sharpener, two notebooks further back (one red, 1 grey, red on the left), a pair of scissors on the right, 3 paper clips in front of the scissors, and a single calculator at the very back."
requests:
  - text: "the scissors"
    targets: ["scissors-1"]
  - text: "a paper clip"
    targets: ["clip-1", "clip-2", "clip-3"]
  - text: "the red notebook"
    targets: ["nb-red"]
  - text: "something to rub out a mistake"
    targets: ["eraser-1", "eraser-2"]
objects:
  - id: "pencil-1"
    category: "pencil"
    position: [-0.36, 0.2, 0.004]
  - id: "pencil-2"
    category: "pencil"
    position: [-0.31, 0.2, 0.004]
  - id: "pencil-3"
    category: "pencil"
    position: [-0.26, 0.2, 0.004]
  - id: "pencil-4"
    category: "pencil"
    position: [-0.21, 0.2, 0.004]
  - id: "eraser-1"
    category: "eraser"
    position: [-0.02, 0.2, 0.01]
  - id: "eraser-2"
    category: "eraser"
    position: [0.05, 0.2, 0.01]
  - id: "sharpener-1"
    category: "pencil sharpener"
    position: [0.14, 0.2, 0.012]
  - id: "nb-red"
    category: "notebook"
    position: [-0.2, 0.45, 0.008]
    color: "red"
  - id: "nb-grey"
    category: "notebook"
    position: [0.06, 0.45, 0.008]
    color: "grey"
  - id: "scissors-1"
    category: "scissors"
    position: [0.32, 0.38, 0.008]
  - id: "clip-1"
    category: "paper clip"
    position: [0.3, 0.2, 0.001]
  - id: "clip-2"
    category: "paper clip"
    position: [0.345, 0.2, 0.001]
  - id: "clip-3"
    category: "paper clip"
    position: [0.39, 0.2, 0.001]
  - id: "calc-1"
    category: "calculator"
    position: [0.0, 0.72, 0.01]
