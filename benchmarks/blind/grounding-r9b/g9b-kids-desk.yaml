name: g9b-kids-desk
batch: "grounding-r9b"
description: >
  A child's homework desk. There is a yellow Ticonderoga pencil, a broken pencil
  with no tip, a pink eraser, a plastic pencil sharpener, and a box of Crayola
  crayons. A spiral math workbook lies open with a calculator on it. A juice box
  of Capri Sun, a bag of Goldfish crackers, and a green apple are at the side. A
  fidget spinner and a Lego minifigure are near the lamp.
requests:
  - text: this pencil's busted, I need to fix the point
    kind: use
    targets: [sharpener-1]
  - text: the pencil that actually works
    kind: combined
    targets: [pencil-1]
  - text: I made a mistake on problem four
    kind: need
    targets: [eraser-1]
  - text: the Goldfish, please
    kind: brand
    targets: [bag-1]
  - text: that thing on top of the workbook, can I have it
    kind: reference
    targets: [calculator-1]
  - text: a snack but not the crackers
    kind: negation
    targets: [apple-1, pouch-1]
    why: the juice pouch is arguably a snack; the apple certainly is
  - text: something to color with
    kind: use
    targets: [box-1, pencil-1]
    why: crayons clearly; a pencil can shade too
objects:
  - {id: pencil-1, category: pencil, brand: ticonderoga, color: yellow, position: [-0.30, 0.10, 0.01]}
  - {id: pencil-2, category: pencil, state: broken, position: [-0.25, 0.12, 0.01]}
  - {id: eraser-1, category: eraser, color: pink, position: [-0.18, 0.10, 0.01]}
  - {id: sharpener-1, category: pencil sharpener, material: plastic, position: [-0.10, 0.12, 0.02]}
  - {id: box-1, category: crayons, brand: crayola, position: [-0.35, 0.30, 0.02]}
  - {id: workbook-1, category: workbook, state: open, position: [0.05, 0.25, 0.01]}
  - {id: calculator-1, category: calculator, rests_on: workbook-1, position: [0.05, 0.25, 0.02]}
  - {id: pouch-1, category: juice pouch, brand: capri sun, position: [0.30, 0.15, 0.05]}
  - {id: bag-1, category: bag, brand: goldfish, contents: crackers, position: [0.35, 0.25, 0.04]}
  - {id: apple-1, category: apple, color: green, position: [0.40, 0.10, 0.04]}
  - {id: spinner-1, category: fidget spinner, position: [0.20, 0.45, 0.01]}
  - {id: lego-1, category: minifigure, brand: lego, position: [0.28, 0.45, 0.02]}
