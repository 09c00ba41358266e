name: g11b-kids-desk
batch: "grounding-r11b"
description: >
  A kid's desk with a yellow Ticonderoga pencil, a purple colored pencil, a
  pink eraser, a pencil sharpener, an apple Juicy Juice box, a bag of Goldfish
  crackers, a blue plastic ruler, a notebook with unicorns on the cover, a
  calculator, a green toy dinosaur, a red washable Crayola marker, and a
  lunchbox with a red apple inside.
requests:
  - text: "Mom, the tip of my pencil broke off!"
    kind: need
    targets: [sharpener-1]
  - text: "Can I have a snack that isn't the Goldfish?"
    kind: negation
    targets: [apple-1]
    why: "The juice box is a drink; the apple is the other snack."
  - text: "Which of these is sweet?"
    kind: property
    targets: [juicebox-1, apple-1]
  - text: "I need to cut out this picture for my project."
    kind: use
    targets: []
    why: "There are no scissors or anything else that cuts."
  - text: "Can you pass me a pencil?"
    kind: category
    targets: [pencil-1, pencil-2]
  - text: "Gimme my Goldfish!"
    kind: brand
    targets: [bag-1]
  - text: "Something red I can draw with."
    kind: combined
    targets: [marker-1]
    why: "The marker is red; the apple is red but not for drawing."
  - text: "The dinosaur or the unicorn notebook, I want to show my friend."
    kind: alternative
    targets: [dinosaur-1, notebook-1]
objects:
  - id: pencil-1
    category: pencil
    brand: "ticonderoga"
    color: yellow
    position: [-0.30, 0.15, 0.01]
  - id: pencil-2
    category: colored pencil
    color: purple
    position: [-0.25, 0.17, 0.01]
  - id: eraser-1
    category: eraser
    color: pink
    position: [-0.15, 0.12, 0.01]
  - id: sharpener-1
    category: pencil sharpener
    position: [-0.10, 0.20, 0.02]
  - id: juicebox-1
    category: juice box
    brand: "juicy juice"
    flavor: apple
    position: [0.30, 0.35, 0.06]
  - id: bag-1
    category: bag
    brand: "goldfish"
    contents: crackers
    position: [0.20, 0.40, 0.04]
  - id: ruler-1
    category: ruler
    color: blue
    material: plastic
    position: [0.00, 0.45, 0.00]
  - id: notebook-1
    category: notebook
    pattern: unicorns
    position: [0.00, 0.25, 0.01]
  - id: calculator-1
    category: calculator
    position: [0.15, 0.15, 0.01]
  - id: dinosaur-1
    category: toy dinosaur
    color: green
    position: [-0.40, 0.40, 0.04]
  - id: marker-1
    category: marker
    brand: "crayola"
    color: red
    kind: washable
    position: [-0.20, 0.25, 0.01]
  - id: lunchbox-1
    category: lunchbox
    position: [0.40, 0.15, 0.06]
  - id: apple-1
    category: apple
    color: red
    position: [0.40, 0.15, 0.05]
    in: lunchbox-1
