name: r6b-operator-notes-shop-counter
batch: "reading-r6b"
style: "operator-notes"
description: >
  Bakery counter, viewed from staff side (customers are on the far side). Card
  reader front right, screen up. Receipt printer back right. Centre: 3 paper
  bags in a row, left to right. Bag 1 holds 2 loaves of bread; bag 2 is empty;
  bag 3 holds 1 baguette, sticking out of the top. Front left: glass jar of
  mints, closed. Back left: small potted succulent. Front centre, in front of
  the bags: 1 pair of scissors, open.
requests:
  - text: a loaf of bread
    targets: [loaf-1, loaf-2]
  - text: the empty bag
    targets: [bag-2]
  - text: the bag with the baguette
    targets: [bag-3]
  - text: a paper bag
    targets: [bag-1, bag-2, bag-3]
  - text: the mints
    targets: [jar-1]
  - text: the scissors
    targets: [scissors-1]
objects:
  - id: reader-1
    category: card reader
    position: [0.45, 0.15, 0.02]
  - id: printer-1
    category: receipt printer
    position: [0.45, 0.55, 0.06]
  - id: bag-1
    category: paper bag
    position: [-0.15, 0.35, 0.12]
  - id: loaf-1
    category: loaf
    position: [-0.16, 0.34, 0.06]
    in: bag-1
  - id: loaf-2
    category: loaf
    position: [-0.14, 0.36, 0.14]
    in: bag-1
  - id: bag-2
    category: paper bag
    position: [0.00, 0.35, 0.12]
    state: empty
  - id: bag-3
    category: paper bag
    position: [0.15, 0.35, 0.15]
  - id: baguette-1
    category: baguette
    position: [0.15, 0.35, 0.20]
    in: bag-3
  - id: jar-1
    category: jar
    position: [-0.45, 0.15, 0.06]
    material: glass
    contents: mints
    state: closed
  - id: plant-1
    category: succulent
    position: [-0.45, 0.55, 0.06]
    size: small
  - id: scissors-1
    category: scissors
    position: [0.00, 0.12, 0.005]
    state: open
