name: "g2-school-desk"
batch: "grounding-r2"
description: "A school desk with a green spiral notebook and a math textbook on the left. In the middle a chewed-up yellow pencil, a pink eraser and a blue ballpoint pen, with a plastic ruler in front and a pencil sharpener to the right. There's a TI-84 calculator, a purple Hydro Flask water bottle, and a red apple at the back right."
requests:
  - text: "I need something to rub out this mistake"
    kind: "use"
    targets: ["eraser-1"]
  - text: "can I borrow the TI-84?"
    kind: "brand"
    targets: ["calc-1"]
  - text: "pen or pencil, I don't mind"
    kind: "alternative"
    targets: ["pen-1", "pencil-1"]
  - text: "that thing's all chewed up, gross... give it here anyway"
    kind: "reference"
    targets: ["pencil-1"]
  - text: "something to write with that isn't the pencil"
    kind: "negation"
    targets: ["pen-1"]
  - text: "something to staple these pages"
    kind: "use"
    targets: []
    why: "no stapler on the desk"
objects:
  - id: "notebook-1"
    category: "notebook"
    position: [-0.35, 0.3, 0.01]
    color: "green"
    kind: "spiral"
  - id: "textbook-1"
    category: "textbook"
    position: [-0.35, 0.55, 0.02]
    subject: "math"
  - id: "pencil-1"
    category: "pencil"
    position: [-0.1, 0.25, 0.005]
    color: "yellow"
    state: "chewed"
  - id: "eraser-1"
    category: "eraser"
    position: [0.0, 0.25, 0.01]
    color: "pink"
  - id: "pen-1"
    category: "pen"
    position: [0.1, 0.25, 0.005]
    color: "blue"
    kind: "ballpoint"
  - id: "ruler-1"
    category: "ruler"
    position: [0.0, 0.12, 0.003]
    material: "plastic"
  - id: "sharpener-1"
    category: "pencil sharpener"
    position: [0.22, 0.2, 0.01]
  - id: "calc-1"
    category: "calculator"
    position: [0.25, 0.42, 0.01]
    brand: "texas instruments"
    model: "ti-84"
  - id: "hf-1"
    category: "bottle"
    position: [0.45, 0.3, 0.12]
    brand: "hydro flask"
    color: "purple"
    contents: "water"
  - id: "apple-1"
    category: "apple"
    position: [0.45, 0.55, 0.04]
    color: "red"
