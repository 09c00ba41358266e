name: "g3b-school-desk"
batch: "grounding-r3b"
description: >
  A primary school pupil's desk in the middle of a maths-then-art lesson, with
  supplies spilling out of a pencil case.
requests:
  - text: "can i borrow the ruler or the calculator pls"
    kind: "alternative"
    targets: ["ruler", "calculator"]
  - text: "a plastic thing to draw a straight line with"
    kind: "combined"
    targets: ["ruler"]
  - text: "oops, I wrote the wrong answer"
    kind: "need"
    targets: ["eraser"]
  - text: "pass the Pritt stick?"
    kind: "brand"
    targets: ["gluestick"]
  - text: "my pencil's gone all blunt, is there something to sharpen it with"
    kind: "use"
    targets: ["sharpener"]
  - text: "is there a protractor anywhere?"
    kind: "category"
    targets: []
    why: "There is no protractor on the desk."
objects:
  - id: "pencilcase"
    category: "pencil case"
    state: "open"
    position: [-0.30, 0.45, 0.03]
  - id: "pencil"
    category: "pencil"
    color: "yellow"
    material: "wood"
    position: [-0.10, 0.25, 0.01]
  - id: "eraser"
    category: "eraser"
    color: "pink"
    position: [0.00, 0.22, 0.01]
  - id: "ruler"
    category: "ruler"
    material: "plastic"
    position: [0.10, 0.40, 0.005]
  - id: "sharpener"
    category: "pencil sharpener"
    in: "pencilcase"
    position: [-0.30, 0.45, 0.02]
  - id: "gluestick"
    category: "glue stick"
    brand: "pritt"
    position: [0.25, 0.30, 0.04]
  - id: "scissors"
    category: "scissors"
    color: "blue"
    kind: "safety"
    position: [0.32, 0.45, 0.01]
  - id: "exbook"
    category: "exercise book"
    position: [0.00, 0.35, 0.005]
  - id: "calculator"
    category: "calculator"
    position: [-0.20, 0.30, 0.01]
  - id: "capri"
    category: "pouch"
    brand: "capri-sun"
    contents: "orange juice drink"
    position: [0.38, 0.20, 0.06]
  - id: "redmarker"
    category: "marker"
    color: "red"
    position: [0.15, 0.20, 0.01]
  - id: "blackmarker"
    category: "marker"
    color: "black"
    position: [0.20, 0.18, 0.01]
