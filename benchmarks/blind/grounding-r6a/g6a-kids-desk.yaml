name: g6a-kids-desk
batch: "grounding-r6a"
description: >
  A kid's desk with a box of Crayola crayons, a sharpened yellow pencil and a
  pencil with a broken tip, a pink eraser, a pencil sharpener, a blue plastic
  ruler, a UHU glue stick, a Capri Sun fruit punch pouch, a bag of Goldfish
  crackers, a lunchbox with an apple inside, a calculator and a Lego
  minifigure.
requests:
  - text: I made a mistake on my homework!
    kind: need
    targets: [eraser-1]
  - text: Can I have the thing that makes pencils pointy again?
    kind: use
    targets: [sharpener-1]
  - text: A pencil that actually works, not the broken one.
    kind: negation
    targets: [pencil-1]
  - text: Where are my Crayola markers?
    kind: brand
    targets: []
    why: The Crayola box holds crayons; there are no markers on the desk.
  - text: Can I have a snack?
    kind: category
    targets: [bag-1, apple-1]
    why: The Goldfish crackers and the apple in the lunchbox are snacks; the Capri Sun is a drink.
  - text: Have I got anything sticky?
    kind: property
    targets: [gluestick-1]
  - text: The calculator or the ruler, please.
    kind: alternative
    targets: [calculator-1, ruler-1]
  - text: That little Lego guy, can I have him back?
    kind: reference
    targets: [figure-1]
objects:
  - id: box-1
    category: box
    brand: crayola
    contents: crayons
    position: [-0.4, 0.35, 0.03]
  - id: pencil-1
    category: pencil
    color: yellow
    state: sharpened
    position: [-0.2, 0.15, 0.004]
  - id: pencil-2
    category: pencil
    state: broken tip
    position: [-0.15, 0.18, 0.004]
  - id: eraser-1
    category: eraser
    color: pink
    position: [-0.05, 0.2, 0.01]
  - id: sharpener-1
    category: pencil sharpener
    position: [0.0, 0.3, 0.015]
  - id: ruler-1
    category: ruler
    material: plastic
    color: blue
    position: [0.0, 0.1, 0.003]
  - id: gluestick-1
    category: glue stick
    brand: uhu
    position: [0.1, 0.35, 0.04]
  - id: pouch-1
    category: juice pouch
    brand: capri sun
    flavor: fruit punch
    position: [0.2, 0.4, 0.06]
  - id: bag-1
    category: bag
    brand: goldfish
    contents: crackers
    position: [0.3, 0.3, 0.04]
  - id: lunchbox-1
    category: lunchbox
    position: [0.45, 0.45, 0.06]
  - id: apple-1
    category: apple
    position: [0.45, 0.45, 0.04]
    in: lunchbox-1
  - id: calculator-1
    category: calculator
    position: [0.3, 0.15, 0.01]
  - id: figure-1
    category: minifigure
    brand: lego
    position: [-0.3, 0.5, 0.02]
