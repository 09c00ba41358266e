name: g14a-kids-desk
batch: "grounding-r14a"
description: >
  A kid's desk after school: two yellow Ticonderoga pencils, a pink eraser, a
  pencil sharpener, a wooden ruler, a Capri Sun pouch, and a lunchbox with a
  red apple and a peanut butter and jelly sandwich inside. There is also a glue
  stick, a Lego car, a math workbook, a calculator and a pair of green
  blunt-tip scissors.
requests:
  - text: "Something so I can draw a straight line"
    kind: use
    targets: [ruler-1]
  - text: "Oops, I wrote the wrong answer."
    kind: need
    targets: [eraser-1]
  - text: "Can I have my Capri Sun?"
    kind: brand
    targets: [pouch-1]
  - text: "I want something sweet."
    kind: property
    targets: [pouch-1, apple-1, sandwich-1]
    why: the juice, the apple and the jelly sandwich are all sweet
  - text: "Show Grandma the thing I built yesterday!"
    kind: reference
    targets: [lego-1]
  - text: "A pencil or a crayon, I want to colour."
    kind: alternative
    targets: [pencil-1, pencil-2]
    why: there are no crayons, so a pencil is the only option
  - text: "Something from my lunchbox that isn't fruit"
    kind: combined
    targets: [sandwich-1]
  - text: "Can I have a juice box or some milk?"
    kind: alternative
    targets: [pouch-1]
    why: the Capri Sun pouch is the only juice and there is no milk
objects:
  - id: pencil-1
    category: pencil
    brand: ticonderoga
    color: yellow
    position: [-0.35, 0.15, 0.01]
  - id: pencil-2
    category: pencil
    brand: ticonderoga
    color: yellow
    position: [-0.30, 0.17, 0.01]
  - id: eraser-1
    category: eraser
    color: pink
    position: [-0.22, 0.12, 0.01]
  - id: sharpener-1
    category: pencil sharpener
    position: [-0.15, 0.20, 0.02]
  - id: ruler-1
    category: ruler
    material: wood
    position: [0.00, 0.08, 0.00]
  - id: pouch-1
    category: juice pouch
    brand: capri sun
    position: [0.30, 0.35, 0.05]
  - id: lunchbox-1
    category: lunchbox
    position: [0.38, 0.50, 0.07]
  - id: apple-1
    category: apple
    color: red
    position: [0.35, 0.50, 0.06]
    in: lunchbox-1
  - id: sandwich-1
    category: sandwich
    kind: peanut butter and jelly
    position: [0.41, 0.50, 0.04]
    in: lunchbox-1
  - id: gluestick-1
    category: glue stick
    position: [-0.10, 0.35, 0.02]
  - id: lego-1
    category: toy car
    brand: lego
    position: [0.15, 0.45, 0.04]
  - id: workbook-1
    category: workbook
    subject: math
    position: [-0.05, 0.30, 0.01]
  - id: calc-1
    category: calculator
    position: [0.10, 0.25, 0.01]
  - id: scissors-1
    category: scissors
    color: green
    kind: blunt-tip
    position: [0.20, 0.15, 0.01]
