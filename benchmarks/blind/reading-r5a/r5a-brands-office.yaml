name: r5a-brands-office
batch: "reading-r5a"
style: "brands"
description: >
  On the desk: a can of Coke, a black Sharpie, my MacBook, a dog-eared copy of
  The Great Gatsby, a pad of Post-its, two Bic pens (one blue, one red), a
  Moleskine notebook and a bottle of Evian.
requests:
  - text: the Coke
    targets: [can-1]
  - text: hand me a Bic
    targets: [pen-1, pen-2]
  - text: the red pen
    targets: [pen-2]
  - text: the Sharpie
    targets: [marker-1]
  - text: my copy of Gatsby
    targets: [book-1]
  - text: some water
    targets: [bottle-1]
  - text: the MacBook
    targets: [laptop-1]
objects:
  - {id: can-1, category: can, position: [0.40, 0.35, 0.06], brand: coca-cola}
  - {id: marker-1, category: marker, position: [-0.10, 0.12, 0.008], brand: sharpie, color: black}
  - {id: laptop-1, category: laptop, position: [0.00, 0.40, 0.01], brand: apple, model: macbook}
  - {id: book-1, category: book, position: [-0.40, 0.45, 0.015], title: the great gatsby, state: dog-eared}
  - {id: pad-1, category: sticky note pad, position: [-0.30, 0.15, 0.008], brand: post-it}
  - {id: pen-1, category: pen, position: [0.15, 0.12, 0.005], brand: bic, color: blue}
  - {id: pen-2, category: pen, position: [0.20, 0.12, 0.005], brand: bic, color: red}
  - {id: notebook-1, category: notebook, position: [0.30, 0.15, 0.01], brand: moleskine}
  - {id: bottle-1, category: bottle, position: [0.50, 0.50, 0.10], brand: evian, contents: water}
