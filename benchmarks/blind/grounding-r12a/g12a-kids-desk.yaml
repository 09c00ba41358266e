name: g12a-kids-desk
batch: "grounding-r12a"
description: >
  A kid's desk: a box of Crayola crayons, a sharpened yellow Ticonderoga
  pencil, a pencil with a broken tip, a pencil sharpener, a pink eraser, a
  purple plastic ruler, a Capri Sun fruit punch pouch, a bag of Goldfish
  crackers, a green apple, a math workbook, a glue stick, a pair of blue
  safety scissors and a green toy dinosaur.
requests:
  - text: "can I have a snack?"
    kind: category
    targets: [goldfish-1, apple-1]
  - text: "where's my Capri Sun"
    kind: brand
    targets: [capri-sun-1]
  - text: "oops, I wrote the wrong answer on my homework"
    kind: need
    targets: [eraser-1]
  - text: "a pencil that isn't broken"
    kind: negation
    targets: [pencil-1]
  - text: "that one with the snapped tip, throw it over and I'll sharpen it"
    kind: reference
    targets: [pencil-2]
  - text: "something to cut out this picture"
    kind: use
    targets: [scissors-1]
  - text: "a banana or an orange, please"
    kind: alternative
    targets: []
    why: The only fruit on the desk is a green apple.
  - text: "something green that I can eat"
    kind: combined
    targets: [apple-1]
objects:
  - id: crayons-1
    category: box
    brand: crayola
    contents: crayons
    position: [-0.40, 0.40, 0.03]
  - id: pencil-1
    category: pencil
    brand: ticonderoga
    color: yellow
    state: sharpened
    position: [-0.20, 0.20, 0.005]
  - id: pencil-2
    category: pencil
    state: broken tip
    position: [-0.15, 0.22, 0.005]
  - id: sharpener-1
    category: pencil sharpener
    position: [-0.05, 0.35, 0.01]
  - id: eraser-1
    category: eraser
    color: pink
    position: [0.00, 0.20, 0.01]
  - id: ruler-1
    category: ruler
    material: plastic
    color: purple
    position: [0.10, 0.12, 0.003]
  - id: capri-sun-1
    category: juice pouch
    brand: capri sun
    flavor: fruit punch
    position: [0.40, 0.45, 0.06]
  - id: goldfish-1
    category: bag
    brand: goldfish
    contents: crackers
    position: [0.30, 0.50, 0.05]
  - id: apple-1
    category: apple
    color: green
    position: [0.45, 0.30, 0.04]
  - id: workbook-1
    category: workbook
    kind: math
    position: [0.05, 0.40, 0.01]
  - id: glue-1
    category: glue stick
    position: [-0.30, 0.15, 0.01]
  - id: scissors-1
    category: scissors
    kind: safety
    color: blue
    position: [0.20, 0.18, 0.01]
  - id: dino-1
    category: toy dinosaur
    color: green
    position: [0.50, 0.15, 0.04]
