name: g13a-kids-desk
batch: "grounding-r13a"
description: >
  A kid's desk with a box of Crayola crayons, a zipped pencil case holding a
  yellow pencil and a pink eraser, a pencil sharpener, a Capri Sun juice
  pouch, a lunchbox, a Lego minifigure, a maths workbook, a ruler, a pair of
  blue safety scissors, a red apple and a bag of Goldfish crackers.
requests:
  - text: "Can I have a snack? Pleeease?"
    kind: category
    targets: [apple-1, bag-1]
  - text: "Where did my Capri Sun go?"
    kind: brand
    targets: [pouch-1]
  - text: "I messed up on question four."
    kind: need
    targets: [eraser-1]
  - text: "My pencil's all blunt. What do I use to make it pointy again?"
    kind: use
    targets: [sharpener-1]
  - text: "The pencil that's zipped in that case."
    kind: reference
    targets: [pencil-1]
  - text: "I want a drink that isn't juice."
    kind: negation
    targets: []
    why: "the only drink is the Capri Sun, which is juice"
  - text: "Crayons or markers, I want to colour in."
    kind: alternative
    targets: [box-1]
  - text: "Something red that I can eat."
    kind: combined
    targets: [apple-1]
objects:
  - id: box-1
    category: box
    brand: crayola
    contents: crayons
    position: [-0.45, 0.4, 0.02]
  - id: case-1
    category: pencil case
    state: zipped
    position: [-0.25, 0.3, 0.03]
  - id: pencil-1
    category: pencil
    color: yellow
    position: [-0.27, 0.3, 0.03]
    in: case-1
  - id: eraser-1
    category: eraser
    color: pink
    position: [-0.22, 0.3, 0.03]
    in: case-1
  - id: sharpener-1
    category: pencil sharpener
    position: [-0.1, 0.2, 0.02]
  - id: pouch-1
    category: pouch
    brand: capri sun
    contents: juice
    position: [0.3, 0.5, 0.07]
  - id: lunchbox-1
    category: lunchbox
    position: [0.45, 0.6, 0.06]
  - id: figure-1
    category: minifigure
    brand: lego
    position: [0.15, 0.25, 0.02]
  - id: workbook-1
    category: workbook
    subject: maths
    position: [0.0, 0.4, 0.01]
  - id: ruler-1
    category: ruler
    position: [0.0, 0.6, 0.01]
  - id: scissors-1
    category: scissors
    kind: safety
    color: blue
    position: [0.2, 0.15, 0.01]
  - id: apple-1
    category: apple
    color: red
    position: [0.4, 0.3, 0.04]
  - id: bag-1
    category: bag
    brand: goldfish
    contents: crackers
    position: [0.5, 0.4, 0.04]
