name: r1-digits-stationery
batch: reading-r1
style: digits
description: "On the desk: a couple of pens, 4 pencils, a pair of scissors, three erasers, one ruler, and half a dozen paper clips in a little dish."
requests:
  - text: "the scissors"
    targets: ["scissors-1"]
  - text: "an eraser"
    targets: ["eraser-1", "eraser-2", "eraser-3"]
  - text: "something to write with"
    targets: ["pen-1", "pen-2", "pencil-1", "pencil-2", "pencil-3", "pencil-4"]
  - text: "a paper clip"
    targets: ["clip-1", "clip-2", "clip-3", "clip-4", "clip-5", "clip-6"]
objects:
  - {id: "pen-1", category: "pen", position: [-0.4, 0.3, 0.01]}
  - {id: "pen-2", category: "pen", position: [-0.36, 0.3, 0.01]}
  - {id: "pencil-1", category: "pencil", position: [-0.25, 0.3, 0.01]}
  - {id: "pencil-2", category: "pencil", position: [-0.21, 0.3, 0.01]}
  - {id: "pencil-3", category: "pencil", position: [-0.17, 0.3, 0.01]}
  - {id: "pencil-4", category: "pencil", position: [-0.13, 0.3, 0.01]}
  - {id: "scissors-1", category: "scissors", position: [0.0, 0.5, 0.01]}
  - {id: "eraser-1", category: "eraser", position: [0.05, 0.3, 0.01]}
  - {id: "eraser-2", category: "eraser", position: [0.1, 0.3, 0.01]}
  - {id: "eraser-3", category: "eraser", position: [0.15, 0.3, 0.01]}
  - {id: "ruler-1", category: "ruler", position: [0.0, 0.2, 0.003]}
  - {id: "dish-1", category: "dish", position: [0.3, 0.5, 0.015]}
  - {id: "clip-1", category: "paper clip", position: [0.28, 0.49, 0.01], in: "dish-1"}
  - {id: "clip-2", category: "paper clip", position: [0.29, 0.49, 0.01], in: "dish-1"}
  - {id: "clip-3", category: "paper clip", position: [0.3, 0.49, 0.01], in: "dish-1"}
  - {id: "clip-4", category: "paper clip", position: [0.28, 0.51, 0.01], in: "dish-1"}
  - {id: "clip-5", category: "paper clip", position: [0.29, 0.51, 0.01], in: "dish-1"}
  - {id: "clip-6", category: "paper clip", position: [0.3, 0.51, 0.01], in: "dish-1"}
