name: r4b-brands-desk
batch: "reading-r4b"
style: "brands"
description: >
  On my desk right now: a can of Coke (not opened yet), a Sharpie, two Bic biros, my
  MacBook with the lid up, my Moleskine, a copy of The Hobbit with a Post-it sticking
  out of it to mark my page, and a bottle of Evian that's half drunk.
requests:
  - text: the Coke
    targets: [can-1]
  - text: a Bic
    targets: [pen-1, pen-2]
  - text: something to write with
    targets: [pen-1, pen-2, marker-1]
  - text: The Hobbit
    targets: [book-1]
  - text: my Moleskine
    targets: [notebook-1]
  - text: the water
    targets: [bottle-1]
  - text: a Pepsi
    targets: []
objects:
  - {id: can-1, category: can, brand: coca-cola, state: unopened, position: [-0.40, 0.55, 0.06]}
  - {id: marker-1, category: marker, brand: sharpie, position: [0.30, 0.25, 0.01]}
  - {id: pen-1, category: pen, brand: bic, position: [0.35, 0.22, 0.005]}
  - {id: pen-2, category: pen, brand: bic, position: [0.38, 0.26, 0.005]}
  - {id: laptop-1, category: laptop, brand: macbook, state: open, position: [0.0, 0.50, 0.10]}
  - {id: notebook-1, category: notebook, brand: moleskine, position: [-0.25, 0.25, 0.01]}
  - {id: book-1, category: book, title: the hobbit, position: [0.40, 0.55, 0.02]}
  - {id: note-1, category: sticky note, brand: post-it, in: book-1, position: [0.40, 0.58, 0.02]}
  - {id: bottle-1, category: bottle, brand: evian, state: half drunk, position: [-0.50, 0.30, 0.10]}
