name: g4a-kids-desk
batch: "grounding-r4a"
description: >
  A kid's desk with a box of Crayola markers, a pencil whose tip has snapped,
  a freshly sharpened pencil, a pink eraser, a pencil sharpener, a ruler, a
  juice box of apple juice, a bag of Goldfish crackers, a glue stick, a pair of
  safety scissors with blue handles and a maths workbook.
requests:
  - text: not that pencil, the point's snapped off. the other one
    kind: negation
    targets: [pencil-2]
  - text: it broke again! give it here and I'll sharpen it
    kind: reference
    targets: [pencil-1]
  - text: I need to draw a straight line for my graph
    kind: use
    targets: [ruler-1]
  - text: oops, I wrote the wrong answer on my homework
    kind: need
    targets: [eraser-1]
  - text: can I have some Goldfish please?
    kind: brand
    targets: [bag-1]
  - text: can I have a drink?
    kind: category
    targets: [juicebox-1]
  - text: give me the pink thing
    kind: property
    targets: [eraser-1]
  - text: something I can write with straight away, not a marker
    kind: combined
    targets: [pencil-2]
    why: the broken pencil needs sharpening first and markers are ruled out
objects:
  - id: box-1
    category: box
    brand: crayola
    contents: markers
    position: [-0.40, 0.35, 0.02]
  - id: pencil-1
    category: pencil
    state: broken tip
    position: [-0.20, 0.15, 0.01]
  - id: pencil-2
    category: pencil
    state: sharpened
    position: [-0.12, 0.15, 0.01]
  - id: eraser-1
    category: eraser
    color: pink
    position: [0.00, 0.12, 0.01]
  - id: sharpener-1
    category: pencil sharpener
    position: [0.08, 0.20, 0.01]
  - id: ruler-1
    category: ruler
    position: [0.00, 0.45, 0.01]
  - id: juicebox-1
    category: juice box
    contents: apple juice
    position: [0.35, 0.30, 0.05]
  - id: bag-1
    category: bag
    brand: goldfish
    contents: crackers
    position: [0.40, 0.15, 0.03]
  - id: gluestick-1
    category: glue stick
    position: [-0.30, 0.10, 0.02]
  - id: scissors-1
    category: scissors
    kind: safety scissors
    color: blue
    position: [0.20, 0.10, 0.01]
  - id: workbook-1
    category: workbook
    subject: maths
    position: [0.10, 0.35, 0.01]
