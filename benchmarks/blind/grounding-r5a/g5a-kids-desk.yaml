name: g5a-kids-desk
batch: "grounding-r5a"
description: >
  A kid's desk has a tin of Crayola coloured pencils, a red pencil sharpener, a
  pink eraser, a glue stick, a Capri Sun juice pouch, a lunchbox with a red
  apple inside, a blue plastic ruler, a maths workbook, a LEGO spaceship, a
  calculator, a pair of green safety scissors, and a bag of Goldfish crackers.
requests:
  - text: "Oops, I spelled it wrong again."
    kind: need
    targets: [eraser-1]
  - text: "Can you give me something to make my pencil pointy?"
    kind: use
    targets: [sharpener-1]
  - text: "Can I have the Capri Sun now?"
    kind: brand
    targets: [pouch-1]
  - text: "Mum, can I have a snack?"
    kind: category
    targets: [apple-1, bag-1]
  - text: "Give me something red."
    kind: property
    targets: [sharpener-1, apple-1]
  - text: "I want the scissors or the glue stick."
    kind: alternative
    targets: [scissors-1, gluestick-1]
  - text: "Where's that thing I built yesterday? I want to show Grandma."
    kind: reference
    targets: [lego-1]
  - text: "Pass me the red plastic ruler."
    kind: combined
    targets: []
    why: The only ruler is blue.
objects:
  - id: tin-1
    category: tin
    brand: crayola
    contents: coloured pencils
    position: [-0.40, 0.40, 0.02]
  - id: sharpener-1
    category: pencil sharpener
    color: red
    position: [-0.30, 0.25, 0.015]
  - id: eraser-1
    category: eraser
    color: pink
    position: [-0.22, 0.20, 0.01]
  - id: gluestick-1
    category: glue stick
    position: [-0.12, 0.30, 0.02]
  - id: pouch-1
    category: juice pouch
    brand: capri sun
    contents: juice
    position: [0.40, 0.50, 0.06]
  - id: lunchbox-1
    category: lunchbox
    position: [0.35, 0.35, 0.05]
  - id: apple-1
    category: apple
    color: red
    in: lunchbox-1
    position: [0.35, 0.35, 0.05]
  - id: ruler-1
    category: ruler
    color: blue
    material: plastic
    position: [0.00, 0.12, 0.005]
  - id: workbook-1
    category: workbook
    kind: maths
    position: [0.05, 0.25, 0.01]
  - id: lego-1
    category: spaceship
    brand: lego
    position: [-0.10, 0.55, 0.06]
  - id: calculator-1
    category: calculator
    position: [0.20, 0.20, 0.01]
  - id: scissors-1
    category: scissors
    color: green
    kind: safety scissors
    position: [0.12, 0.15, 0.01]
  - id: bag-1
    category: bag
    brand: goldfish
    contents: crackers
    position: [0.25, 0.45, 0.04]
