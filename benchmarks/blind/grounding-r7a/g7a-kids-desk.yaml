name: g7a-kids-desk
batch: "grounding-r7a"
description: >
  A kid's homework desk. There is a box of Crayola crayons, a freshly sharpened
  yellow Ticonderoga pencil, a pink pencil with a broken tip, an eraser, a
  pencil sharpener, a plastic ruler, a bottle of Elmer's glue, a fruit punch
  Capri Sun pouch, an apple juice box, a bag of Goldfish crackers, a Paw Patrol
  lunchbox with an apple inside, a math workbook and a calculator.
requests:
  - kind: category
    text: where's a pencil?
    targets: [pencil-1, pencil-2]
  - kind: brand
    text: can I have the Goldfish now?
    targets: [bag-1]
  - kind: need
    text: I spelled this word wrong and I need to fix it
    targets: [eraser-1]
  - kind: negation
    text: a juice that isn't apple
    targets: [pouch-1]
  - kind: use
    text: I have to draw a really straight line
    targets: [ruler-1]
  - kind: property
    text: I want something sweet
    targets: [pouch-1, box-2, apple-1]
    why: The juices and the apple are sweet; Goldfish crackers are salty.
  - kind: reference
    text: the lunchbox with the dogs on it, give me what's inside
    targets: [apple-1]
  - kind: combined
    text: a sharp pencil that isn't the yellow one
    targets: []
    why: The only other pencil, the pink one, has a broken tip.
objects:
  - id: box-1
    category: box
    brand: crayola
    contents: crayons
    position: [-0.45, 0.40, 0.02]
  - id: pencil-1
    category: pencil
    brand: ticonderoga
    color: yellow
    state: sharpened
    position: [-0.20, 0.15, 0.01]
  - id: pencil-2
    category: pencil
    color: pink
    state: broken tip
    position: [-0.15, 0.18, 0.01]
  - id: eraser-1
    category: eraser
    position: [-0.05, 0.12, 0.01]
  - id: sharpener-1
    category: pencil sharpener
    position: [0.00, 0.25, 0.02]
  - id: ruler-1
    category: ruler
    material: plastic
    position: [0.10, 0.10, 0.00]
  - id: glue-1
    category: glue
    brand: elmer's
    position: [-0.30, 0.50, 0.06]
  - id: pouch-1
    category: juice pouch
    brand: capri sun
    flavor: fruit punch
    position: [0.30, 0.45, 0.06]
  - id: box-2
    category: juice box
    contents: apple juice
    position: [0.38, 0.45, 0.05]
  - id: bag-1
    category: bag
    brand: goldfish
    contents: crackers
    position: [0.45, 0.30, 0.04]
  - id: lunchbox-1
    category: lunchbox
    brand: paw patrol
    position: [0.40, 0.60, 0.08]
  - id: apple-1
    category: apple
    position: [0.40, 0.60, 0.08]
    in: lunchbox-1
  - id: workbook-1
    category: workbook
    kind: math
    position: [0.05, 0.40, 0.01]
  - id: calculator-1
    category: calculator
    position: [-0.35, 0.20, 0.01]
