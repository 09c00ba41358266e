name: g8a-kids-desk
batch: "grounding-r8a"
description: >
  A kid's desk with a yellow Ticonderoga pencil, a mechanical pencil, a pink
  eraser, a pencil sharpener, a ruler, a box of Crayola colored pencils, a pair
  of blunt-tip safety scissors, a juice box of apple juice, a bag of Goldfish
  crackers, a spiral notebook, and a calculator.
requests:
  - text: Something to draw straight lines with?
    kind: use
    targets: [ruler-1]
  - text: A pencil, but not the yellow one.
    kind: negation
    targets: [pencil-2]
  - text: Oops, I messed up on my homework.
    kind: need
    targets: [eraser-1]
  - text: can I have a snack
    kind: category
    targets: [bag-1]
  - text: where's my Ticonderoga?
    kind: brand
    targets: [pencil-1]
  - text: Hand me something with numbers on it.
    kind: property
    targets: [ruler-1, calculator-1]
  - text: That juice box, can you poke the straw in and give it here?
    kind: reference
    targets: [juice-box-1]
  - text: I need a pen or a marker.
    kind: alternative
    targets: []
    why: there are only pencils and colored pencils, no pens or markers
objects:
  - {id: pencil-1, category: pencil, brand: ticonderoga, color: yellow, position: [-0.30, 0.15, 0.01]}
  - {id: pencil-2, category: pencil, kind: mechanical, position: [-0.25, 0.18, 0.01]}
  - {id: eraser-1, category: eraser, color: pink, position: [-0.15, 0.12, 0.01]}
  - {id: sharpener-1, category: pencil sharpener, position: [-0.08, 0.20, 0.02]}
  - {id: ruler-1, category: ruler, position: [0.00, 0.10, 0.01]}
  - {id: box-1, category: box, brand: crayola, contents: colored pencils, position: [0.15, 0.25, 0.02]}
  - {id: scissors-1, category: scissors, kind: blunt-tip, position: [0.25, 0.15, 0.01]}
  - {id: juice-box-1, category: juice box, contents: apple juice, position: [0.40, 0.40, 0.05]}
  - {id: bag-1, category: bag, brand: goldfish, contents: crackers, position: [0.45, 0.25, 0.03]}
  - {id: notebook-1, category: notebook, kind: spiral, position: [0.05, 0.35, 0.01]}
  - {id: calculator-1, category: calculator, position: [-0.40, 0.35, 0.01]}
