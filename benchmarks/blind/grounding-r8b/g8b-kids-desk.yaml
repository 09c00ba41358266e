name: g8b-kids-desk
batch: "grounding-r8b"
description: >
  A kid's desk with a box of Crayola crayons, a blunt yellow pencil and a sharp
  green pencil, a pencil sharpener, a pink eraser, a blue Paw Patrol lunchbox,
  a red apple, an orange Capri Sun pouch, a GoGo squeeZ applesauce pouch, a
  glue stick, a purple plastic ruler, a math workbook and a little red toy car.
requests:
  - text: "Can I have a pencil that actually has a point?"
    kind: property
    targets: [pencil-2]
  - text: "The yellow one's no good, what can I sharpen it with?"
    kind: use
    targets: [sharpener-1]
  - text: "Pass me something red."
    kind: property
    targets: [apple-1, car-1]
  - text: "I'm starving, is there a snack?"
    kind: category
    targets: [apple-1, pouch-2]
    why: The apple and the applesauce are snacks; the Capri Sun is a drink and the lunchbox's contents are unknown.
  - text: "Oops, I got one of my sums wrong."
    kind: need
    targets: [eraser-1]
  - text: "The Capri Sun or the applesauce, I don't mind."
    kind: alternative
    targets: [pouch-1, pouch-2]
  - text: "The red thing that isn't food."
    kind: combined
    targets: [car-1]
  - text: "Can I have a toy? Not the car though."
    kind: negation
    targets: []
    why: The car is the only toy.
objects:
  - id: box-1
    category: box
    brand: crayola
    contents: crayons
    position: [-0.40, 0.35, 0.02]
  - id: pencil-1
    category: pencil
    color: yellow
    state: blunt
    position: [-0.20, 0.10, 0.005]
  - id: pencil-2
    category: pencil
    color: green
    state: sharp
    position: [-0.15, 0.12, 0.005]
  - id: sharpener-1
    category: pencil sharpener
    position: [-0.05, 0.30, 0.01]
  - id: eraser-1
    category: eraser
    color: pink
    position: [0.00, 0.15, 0.01]
  - id: lunchbox-1
    category: lunchbox
    color: blue
    pattern: paw patrol
    position: [0.40, 0.45, 0.07]
  - id: apple-1
    category: apple
    color: red
    position: [0.25, 0.40, 0.04]
  - id: pouch-1
    category: juice pouch
    brand: capri sun
    flavor: orange
    position: [0.30, 0.25, 0.02]
  - id: pouch-2
    category: pouch
    brand: gogo squeez
    contents: applesauce
    position: [0.20, 0.22, 0.02]
  - id: glue-1
    category: glue stick
    position: [-0.30, 0.20, 0.015]
  - id: ruler-1
    category: ruler
    material: plastic
    color: purple
    position: [0.05, 0.05, 0.003]
  - id: workbook-1
    category: workbook
    subject: math
    position: [0.05, 0.25, 0.01]
  - id: car-1
    category: toy car
    color: red
    position: [0.45, 0.15, 0.02]
