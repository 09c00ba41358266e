name: g6b-kids-desk
batch: "grounding-r6b"
description: >
  A child's desk holds a box of Crayola crayons, a yellow pencil, a pink
  eraser, a pencil sharpener, a UHU glue stick, a Capri Sun juice pouch, a bag
  of Goldfish crackers, a red apple, a wooden ruler, a math workbook, a Lego
  minifigure and a purple Hydro Flask water bottle.
requests:
  - text: "Can I have a snack?"
    kind: category
    targets: [bag-1, apple-1]
  - text: "Where's my Capri Sun?"
    kind: brand
    targets: [pouch-1]
  - text: "I wrote the wrong answer for number four."
    kind: need
    targets: [eraser-1]
  - text: "I want to stick this drawing into my book."
    kind: use
    targets: [gluestick-1]
  - text: "I'm thirsty but I don't want juice."
    kind: negation
    targets: [bottle-1]
  - text: "Where'd my little Lego guy go? Can you pass him?"
    kind: reference
    targets: [figure-1]
  - text: "Crayons or a pencil, I wanna draw."
    kind: alternative
    targets: [box-1, pencil-1]
  - text: "A crunchy snack that isn't fish-shaped."
    kind: combined
    targets: [apple-1]
    why: Goldfish crackers are fish-shaped; the apple is the other crunchy snack.
objects:
  - id: box-1
    category: box
    brand: crayola
    contents: crayons
    position: [-0.35, 0.30, 0.02]
  - id: pencil-1
    category: pencil
    color: yellow
    position: [-0.20, 0.10, 0.01]
  - id: eraser-1
    category: eraser
    color: pink
    position: [-0.12, 0.12, 0.01]
  - id: sharpener-1
    category: pencil sharpener
    position: [-0.05, 0.15, 0.01]
  - id: gluestick-1
    category: glue stick
    brand: uhu
    position: [0.02, 0.25, 0.03]
  - id: pouch-1
    category: juice pouch
    brand: capri sun
    contents: juice
    position: [0.15, 0.35, 0.05]
  - id: bag-1
    category: bag
    brand: goldfish
    contents: crackers
    position: [0.25, 0.30, 0.05]
  - id: apple-1
    category: apple
    color: red
    position: [0.33, 0.20, 0.04]
  - id: ruler-1
    category: ruler
    material: wood
    position: [0.00, 0.05, 0.00]
  - id: workbook-1
    category: workbook
    subject: math
    position: [0.10, 0.15, 0.01]
  - id: figure-1
    category: minifigure
    brand: lego
    position: [0.40, 0.10, 0.02]
  - id: bottle-1
    category: water bottle
    brand: hydro flask
    color: purple
    contents: water
    position: [0.45, 0.40, 0.12]
