name: g10b-kids-desk
batch: "grounding-r10b"
description: >
  A kid's desk with a sharpened yellow pencil and a blunt pencil, a pink
  eraser, a pencil sharpener, a fruit punch Capri Sun, a blue lunchbox with an
  apple and an Oreo cookie inside, a calculator, a plastic ruler, a maths
  workbook, a Lego minifigure, purple headphones and a green water bottle.
requests:
  - text: "Can I have a pencil? Not the blunt one."
    kind: negation
    targets: [pencil-1]
  - text: "I need something to rub out this mistake."
    kind: use
    targets: [eraser-1]
  - text: "Aw, my pencil tip just snapped."
    kind: need
    targets: [sharpener-1, pencil-1]
    why: either the sharpener or the sharp pencil solves it.
  - text: "Can I have my Capri Sun?"
    kind: brand
    targets: [pouch-1]
  - text: "Give me the cookie out of that lunchbox."
    kind: reference
    targets: [cookie-1]
  - text: "Is there any juice?"
    kind: category
    targets: [pouch-1]
  - text: "Where's the pen I was using? Can I have it back?"
    kind: reference
    targets: []
    why: there is no pen on the desk, only pencils.
  - text: "Something sweet from my lunchbox."
    kind: combined
    targets: [apple-1, cookie-1]
objects:
  - id: pencil-1
    category: pencil
    color: yellow
    state: sharpened
    position: [-0.20, 0.10, 0.004]
  - id: pencil-2
    category: pencil
    state: blunt
    position: [-0.15, 0.12, 0.004]
  - id: eraser-1
    category: eraser
    color: pink
    position: [-0.05, 0.10, 0.01]
  - id: sharpener-1
    category: pencil sharpener
    position: [0.00, 0.15, 0.01]
  - id: pouch-1
    category: juice pouch
    brand: capri sun
    flavor: fruit punch
    position: [0.30, 0.20, 0.05]
  - id: lunchbox-1
    category: lunchbox
    color: blue
    position: [0.40, 0.45, 0.06]
  - id: apple-1
    category: apple
    position: [0.38, 0.45, 0.05]
    in: lunchbox-1
  - id: cookie-1
    category: cookie
    brand: oreo
    position: [0.43, 0.45, 0.02]
    in: lunchbox-1
  - id: calculator-1
    category: calculator
    position: [-0.35, 0.30, 0.01]
  - id: ruler-1
    category: ruler
    material: plastic
    position: [0.00, 0.05, 0.003]
  - id: workbook-1
    category: workbook
    subject: maths
    position: [0.05, 0.30, 0.01]
  - id: figure-1
    category: minifigure
    brand: lego
    position: [-0.45, 0.50, 0.02]
  - id: headphones-1
    category: headphones
    color: purple
    position: [-0.30, 0.55, 0.04]
  - id: bottle-1
    category: bottle
    contents: water
    color: green
    position: [0.50, 0.25, 0.11]
