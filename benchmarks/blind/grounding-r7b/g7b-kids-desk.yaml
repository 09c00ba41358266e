name: g7b-kids-desk
batch: "grounding-r7b"
description: >
  A child's desk. There is a yellow Ticonderoga pencil, a blue colored pencil, a
  pink eraser, a pencil sharpener, a green plastic ruler and a calculator. A
  fruit punch Capri Sun pouch sits beside a lunchbox with a red apple inside it,
  a bag of Goldfish crackers and a spiral notebook.
requests:
  - text: "Can I have my Capri Sun?"
    kind: brand
    targets: [pouch-1]
  - text: "I spelled 'because' wrong again."
    kind: need
    targets: [eraser-1]
  - text: "What can I draw a straight line with?"
    kind: use
    targets: [ruler-1]
  - text: "A pencil that's not the yellow one."
    kind: negation
    targets: [pencil-2]
  - text: "The apple in my lunchbox, please."
    kind: reference
    targets: [apple-1]
  - text: "Something crunchy to munch on."
    kind: property
    targets: [bag-1, apple-1]
  - text: "The calculator or the ruler, I need one for math."
    kind: alternative
    targets: [calculator-1, ruler-1]
  - text: "A chocolatey snack. Not the apple, obviously."
    kind: combined
    targets: []
    why: "Nothing on the desk is chocolate; the snacks are an apple, Goldfish crackers and fruit punch."
objects:
  - id: pencil-1
    category: pencil
    brand: ticonderoga
    color: yellow
    position: [-0.40, 0.15, 0.005]
  - id: pencil-2
    category: colored pencil
    color: blue
    position: [-0.35, 0.16, 0.005]
  - id: eraser-1
    category: eraser
    color: pink
    position: [-0.28, 0.12, 0.01]
  - id: sharpener-1
    category: pencil sharpener
    position: [-0.22, 0.20, 0.01]
  - id: ruler-1
    category: ruler
    material: plastic
    color: green
    position: [-0.10, 0.30, 0.002]
  - id: calculator-1
    category: calculator
    position: [0.05, 0.20, 0.01]
  - id: pouch-1
    category: juice pouch
    brand: capri sun
    flavor: fruit punch
    position: [0.20, 0.30, 0.06]
  - id: lunchbox-1
    category: lunchbox
    position: [0.35, 0.35, 0.06]
  - id: apple-1
    category: apple
    color: red
    in: lunchbox-1
    position: [0.35, 0.35, 0.05]
  - id: bag-1
    category: bag
    brand: goldfish
    contents: crackers
    position: [0.25, 0.15, 0.03]
  - id: notebook-1
    category: notebook
    type: spiral
    position: [-0.05, 0.45, 0.01]
