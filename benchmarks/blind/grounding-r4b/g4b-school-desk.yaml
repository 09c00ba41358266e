name: g4b-school-desk
batch: "grounding-r4b"
description: >
  A child's school desk. There is a yellow Ticonderoga pencil, a mechanical
  pencil, a pink eraser, a plastic ruler, a Texas Instruments calculator, a
  maths textbook, a blue notebook, a Pritt glue stick, a pair of safety
  scissors, a box of Crayola crayons, a pencil sharpener, and a lunchbox with a
  peanut butter sandwich and a Capri Sun inside it.
requests:
  - text: "Can I have a pencil?"
    kind: category
    targets: [pencil-1, pencil-2]
  - text: "I need something to rule a straight line with."
    kind: use
    targets: [ruler-1]
  - text: "I'm starving. Is it lunchtime yet?"
    kind: need
    targets: [sandwich-1]
  - text: "Can I have my Capri Sun?"
    kind: brand
    targets: [juice-1]
  - text: "A pencil, not the clicky one."
    kind: negation
    targets: [pencil-1]
    why: "The clicky one is the mechanical pencil."
  - text: "Anything sticky? My worksheet keeps coming apart."
    kind: property
    targets: [glue-1]
  - text: "Crayons or a pencil, I want to colour in the map."
    kind: alternative
    targets: [box-2, pencil-1, pencil-2]
  - text: "A drink for lunch that isn't juice."
    kind: combined
    targets: []
    why: "The Capri Sun is the only drink on the desk."
objects:
  - id: pencil-1
    category: pencil
    brand: ticonderoga
    color: yellow
    position: [-0.20, 0.10, 0.01]
  - id: pencil-2
    category: pencil
    kind: mechanical
    position: [-0.15, 0.12, 0.01]
  - id: eraser-1
    category: eraser
    color: pink
    position: [-0.05, 0.10, 0.01]
  - id: ruler-1
    category: ruler
    material: plastic
    position: [0.00, 0.20, 0.00]
  - id: calculator-1
    category: calculator
    brand: texas instruments
    position: [0.30, 0.25, 0.01]
  - id: book-1
    category: textbook
    subject: maths
    position: [-0.30, 0.45, 0.02]
  - id: notebook-1
    category: notebook
    color: blue
    position: [0.05, 0.35, 0.01]
  - id: glue-1
    category: glue stick
    brand: pritt
    position: [0.20, 0.10, 0.02]
  - id: scissors-1
    category: scissors
    kind: safety
    position: [0.25, 0.15, 0.01]
  - id: box-2
    category: box
    contents: crayons
    brand: crayola
    position: [0.40, 0.40, 0.02]
  - id: sharpener-1
    category: pencil sharpener
    position: [-0.10, 0.20, 0.01]
  - id: box-1
    category: lunchbox
    position: [0.45, 0.60, 0.05]
  - id: sandwich-1
    category: sandwich
    kind: peanut butter
    position: [0.43, 0.60, 0.04]
    in: box-1
  - id: juice-1
    category: juice pouch
    brand: capri sun
    position: [0.48, 0.60, 0.04]
    in: box-1
