name: g9a-kids-desk
batch: "grounding-r9a"
description: >
  A kid's desk with a box of Crayola crayons, a purple pencil, a pink eraser,
  a pencil sharpener, a pair of safety scissors, a juice box of apple juice,
  a bag of Goldfish crackers, a maths workbook, a LEGO minifigure, and a
  sticker sheet.
requests:
  - text: some stationery
    kind: category
    targets: [crayons-1, pencil-1, eraser-1, sharpener-1, scissors-1, stickers-1]
  - text: my pencil's gone blunt
    kind: need
    targets: [sharpener-1]
  - text: I made a mistake on my sums
    kind: need
    targets: [eraser-1]
  - text: the Goldfish
    kind: brand
    targets: [crackers-1]
  - text: that little LEGO guy, give it here
    kind: reference
    targets: [figure-1]
  - text: something to colour in with, but not the pencil
    kind: negation
    targets: [crayons-1]
  - text: a snack or a drink
    kind: alternative
    targets: [juice-1, crackers-1]
objects:
  - {id: crayons-1, category: crayons, brand: crayola, position: [-0.40, 0.25, 0.02]}
  - {id: pencil-1, category: pencil, color: purple, position: [-0.30, 0.15, 0.01]}
  - {id: eraser-1, category: eraser, color: pink, position: [-0.20, 0.18, 0.01]}
  - {id: sharpener-1, category: pencil sharpener, position: [-0.10, 0.20, 0.02]}
  - {id: scissors-1, category: scissors, kind: safety, position: [0.00, 0.25, 0.01]}
  - {id: juice-1, category: juice box, contents: apple juice, position: [0.15, 0.35, 0.06]}
  - {id: crackers-1, category: crackers, brand: goldfish, position: [0.25, 0.30, 0.05]}
  - {id: workbook-1, category: workbook, position: [0.05, 0.10, 0.01]}
  - {id: figure-1, category: minifigure, brand: lego, position: [0.35, 0.20, 0.02]}
  - {id: stickers-1, category: sticker sheet, position: [0.45, 0.15, 0.01]}
