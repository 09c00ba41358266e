name: g5b-school-desk
batch: "grounding-r5b"
description: >
  A kid's school desk with a yellow Ticonderoga pencil, a pink eraser, a
  blue ballpoint pen, a ruler, a calculator, a glue stick, a pair of
  blunt-tip scissors, a math workbook, a Paw Patrol lunchbox, a juice box, a
  bag of Goldfish crackers, and a red apple.
requests:
  - text: "Can I have a drink?"
    kind: category
    targets: [juicebox-1]
  - text: "Where's my Paw Patrol one?"
    kind: brand
    targets: [lunchbox-1]
  - text: "Something crunchy, please!"
    kind: property
    targets: [bag-1, apple-1]
  - text: "I messed up number four on my worksheet."
    kind: need
    targets: [eraser-1]
    why: "Fixing a mistake means erasing it."
  - text: "Something to write with that isn't the pencil."
    kind: negation
    targets: [pen-1]
  - text: "How do I make my line go straight?"
    kind: use
    targets: [ruler-1]
  - text: "Can I use the red pen?"
    kind: combined
    targets: []
    why: "The only pen is blue."
  - text: "The apple or the Goldfish, I don't care which."
    kind: alternative
    targets: [apple-1, bag-1]
objects:
  - id: pencil-1
    category: pencil
    brand: ticonderoga
    color: yellow
    position: [-0.20, 0.15, 0.005]
  - id: eraser-1
    category: eraser
    color: pink
    position: [-0.10, 0.18, 0.01]
  - id: pen-1
    category: pen
    kind: ballpoint
    color: blue
    position: [-0.25, 0.22, 0.005]
  - id: ruler-1
    category: ruler
    position: [0.00, 0.30, 0.002]
  - id: calculator-1
    category: calculator
    position: [0.25, 0.25, 0.01]
  - id: glue-1
    category: glue stick
    position: [0.15, 0.15, 0.02]
  - id: scissors-1
    category: scissors
    kind: blunt-tip
    position: [0.35, 0.15, 0.005]
  - id: workbook-1
    category: workbook
    position: [0.00, 0.15, 0.006]
  - id: lunchbox-1
    category: lunchbox
    brand: paw patrol
    position: [-0.35, 0.55, 0.08]
  - id: juicebox-1
    category: juice box
    contents: juice
    position: [0.30, 0.55, 0.05]
  - id: bag-1
    category: bag
    contents: crackers
    brand: goldfish
    position: [0.10, 0.55, 0.03]
  - id: apple-1
    category: apple
    color: red
    position: [0.40, 0.45, 0.04]
