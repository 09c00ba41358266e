name: g13b-kids-desk
batch: "grounding-r13b"
description: >
  A child's desk has a Hello Kitty pencil case with two pencils and an eraser
  inside, a box of Crayola markers, a ruler, a pencil sharpener, an apple
  Juicy Juice box, a bag of Goldfish crackers, a math workbook, a pink water
  bottle and a blue water bottle, both full of water, and a glue stick.
requests:
  - text: "I messed up on my homework."
    kind: need
    targets: [eraser-1]
  - text: "Can I use the Crayolas?"
    kind: brand
    targets: [box-1]
  - text: "Pass me a pencil."
    kind: category
    targets: [pencil-1, pencil-2]
  - text: "Something sugary?"
    kind: property
    targets: [juice-1]
    why: "Goldfish crackers are salty, not sugary."
  - text: "I need to draw a straight line."
    kind: use
    targets: [ruler-1]
  - text: "A drink, but not water."
    kind: negation
    targets: [juice-1]
  - text: "That pink one is your sister's, give it to her."
    kind: reference
    targets: [bottle-1]
objects:
  - id: case-1
    category: pencil case
    brand: hello kitty
    position: [-0.30, 0.20, 0.03]
  - id: pencil-1
    category: pencil
    position: [-0.32, 0.20, 0.03]
    in: case-1
  - id: pencil-2
    category: pencil
    position: [-0.30, 0.20, 0.03]
    in: case-1
  - id: eraser-1
    category: eraser
    position: [-0.28, 0.20, 0.03]
    in: case-1
  - id: box-1
    category: box
    brand: crayola
    contents: markers
    position: [-0.10, 0.35, 0.02]
  - id: ruler-1
    category: ruler
    position: [0.00, 0.10, 0.01]
  - id: sharpener-1
    category: pencil sharpener
    position: [0.10, 0.25, 0.02]
  - id: juice-1
    category: juice box
    brand: juicy juice
    flavor: apple
    position: [0.25, 0.30, 0.05]
  - id: bag-1
    category: bag
    brand: goldfish
    contents: crackers
    position: [0.35, 0.20, 0.05]
  - id: workbook-1
    category: workbook
    subject: math
    position: [0.00, 0.30, 0.01]
  - id: bottle-1
    category: water bottle
    color: pink
    contents: water
    position: [0.40, 0.40, 0.10]
  - id: bottle-2
    category: water bottle
    color: blue
    contents: water
    position: [0.50, 0.40, 0.10]
  - id: glue-1
    category: glue stick
    position: [0.20, 0.10, 0.02]
