name: "g3a-homework-desk"
batch: "grounding-r3a"
description: >
  A student's desk during homework: a Texas Instruments calculator, a ruler, a
  yellow pencil, a mechanical pencil, a pink eraser, a pencil sharpener, a
  green notebook, a math textbook, an orange highlighter, a protractor and a
  Hydro Flask water bottle.
requests:
  - text: "can u pass me something to rub this out with"
    kind: "use"
    targets: ["eraser-1"]
  - text: "the green one, please"
    kind: "property"
    targets: ["notebook-1"]
  - text: "my pencil's gone totally blunt"
    kind: "need"
    targets: ["sharpener-1", "pencil-2"]
    why: "either sharpen it or switch to the mechanical pencil, which never needs sharpening"
  - text: "where's the TI? I need it for this problem"
    kind: "brand"
    targets: ["calculator-1"]
  - text: "a pencil, but not the mechanical one"
    kind: "negation"
    targets: ["pencil-1"]
  - text: "do you see a glue stick anywhere?"
    kind: "category"
    targets: []
    why: "there is no glue stick on the desk"
objects:
  - id: "calculator-1"
    category: "calculator"
    brand: "texas instruments"
    position: [0.35, 0.3, 0.01]
  - id: "ruler-1"
    category: "ruler"
    position: [0.0, 0.12, 0.003]
  - id: "pencil-1"
    category: "pencil"
    color: "yellow"
    position: [-0.2, 0.15, 0.005]
  - id: "pencil-2"
    category: "mechanical pencil"
    position: [-0.15, 0.18, 0.005]
  - id: "eraser-1"
    category: "eraser"
    color: "pink"
    position: [-0.3, 0.2, 0.01]
  - id: "sharpener-1"
    category: "pencil sharpener"
    position: [-0.38, 0.25, 0.015]
  - id: "notebook-1"
    category: "notebook"
    color: "green"
    position: [0.05, 0.3, 0.005]
  - id: "textbook-1"
    category: "textbook"
    kind: "math"
    position: [-0.1, 0.55, 0.02]
  - id: "highlighter-1"
    category: "highlighter"
    color: "orange"
    rests_on: "textbook-1"
    position: [-0.1, 0.55, 0.05]
  - id: "protractor-1"
    category: "protractor"
    position: [0.25, 0.15, 0.003]
  - id: "bottle-1"
    category: "water bottle"
    brand: "hydro flask"
    contents: "water"
    position: [0.5, 0.55, 0.12]
