name: g12b-kids-desk
batch: "grounding-r12b"
description: >
  A child's homework desk. A zipped-open pencil case holds a yellow Ticonderoga
  pencil and a pink eraser. Next to it are a box of Crayola markers, a plastic
  ruler, a pencil sharpener, a math workbook, a calculator, a sheet of stickers
  and a LEGO minifigure. A Capri Sun juice pouch sits beside a lunchbox that has
  an apple and a bag of Goldfish crackers inside.
requests:
  - text: I messed up question four, what can I rub it out with?
    kind: use
    targets: [eraser-1]
  - text: can I have a snack?
    kind: category
    targets: [apple-1, bag-1]
  - text: I want the Goldfish
    kind: brand
    targets: [bag-1]
  - text: something crunchy
    kind: property
    targets: [apple-1, bag-1]
  - text: a pencil or a marker, I don't care which
    kind: alternative
    targets: [pencil-1, box-1]
    why: the markers come in their box
  - text: the yellow thing to write with
    kind: combined
    targets: [pencil-1]
  - text: a snack that's not fruit
    kind: negation
    targets: [bag-1]
objects:
  - {id: case-1, category: pencil case, state: open, position: [-0.40, 0.25, 0.03]}
  - {id: pencil-1, category: pencil, brand: ticonderoga, color: yellow, in: case-1, position: [-0.42, 0.25, 0.02]}
  - {id: eraser-1, category: eraser, color: pink, in: case-1, position: [-0.37, 0.26, 0.02]}
  - {id: box-1, category: box, brand: crayola, contents: markers, position: [-0.22, 0.35, 0.02]}
  - {id: ruler-1, category: ruler, material: plastic, position: [-0.10, 0.12, 0.00]}
  - {id: sharpener-1, category: pencil sharpener, position: [-0.25, 0.12, 0.02]}
  - {id: workbook-1, category: workbook, position: [0.05, 0.25, 0.01]}
  - {id: calculator-1, category: calculator, position: [0.20, 0.20, 0.01]}
  - {id: stickers-1, category: stickers, position: [0.18, 0.40, 0.00]}
  - {id: figure-1, category: minifigure, brand: lego, position: [0.30, 0.45, 0.02]}
  - {id: pouch-1, category: juice pouch, brand: capri sun, contents: juice, position: [0.38, 0.30, 0.06]}
  - {id: lunchbox-1, category: lunchbox, position: [0.50, 0.35, 0.06]}
  - {id: apple-1, category: apple, in: lunchbox-1, position: [0.47, 0.35, 0.05]}
  - {id: bag-1, category: bag, brand: goldfish, contents: crackers, in: lunchbox-1, position: [0.53, 0.35, 0.04]}
