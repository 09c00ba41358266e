name: r7b-brands-desk
batch: "reading-r7b"
style: "brands"
description: >
  On my desk right now: an unopened can of Coke, a Sharpie, my copy of The
  Hobbit, the MacBook, a Moleskine notebook, a Starbucks cup that's still
  half full, and a bottle of Evian.
requests:
  - text: the Coke
    targets: [can-1]
  - text: could you get me the Pepsi
    targets: []
  - text: the Sharpie
    targets: [marker-1]
  - text: pass me The Hobbit
    targets: [book-1]
  - text: something to drink
    targets: [can-1, cup-1, bottle-1]
  - text: the water
    targets: [bottle-1]
objects:
  - id: can-1
    category: can
    position: [0.35, 0.30, 0.06]
    brand: coca-cola
    state: unopened
  - id: marker-1
    category: marker
    position: [0.15, 0.15, 0.01]
    brand: sharpie
  - id: book-1
    category: book
    position: [-0.35, 0.30, 0.02]
    title: the hobbit
  - id: laptop-1
    category: laptop
    position: [0.0, 0.45, 0.01]
    brand: apple
    model: macbook
  - id: notebook-1
    category: notebook
    position: [-0.20, 0.15, 0.01]
    brand: moleskine
  - id: cup-1
    category: cup
    position: [0.42, 0.50, 0.07]
    brand: starbucks
    state: half full
  - id: bottle-1
    category: bottle
    position: [0.30, 0.65, 0.12]
    brand: evian
    contents: water
