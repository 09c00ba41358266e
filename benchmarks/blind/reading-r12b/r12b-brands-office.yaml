name: r12b-brands-office
batch: "reading-r12b"
style: "brands"
description: >
  On my desk right now: a can of Diet Coke, a Sharpie with the cap off, a pad of
  Post-its, my MacBook, a Moleskine notebook, a battered copy of The Great
  Gatsby, a Bic biro and my Logitech mouse.
requests:
  - text: pass me the Sharpie
    targets: [marker-1]
  - text: something to write with
    targets: [marker-1, pen-1]
  - text: the Gatsby
    targets: [book-1]
  - text: my Diet Coke
    targets: [can-1]
  - text: the Post-its
    targets: [pad-1]
  - text: the Moleskine
    targets: [notebook-1]
objects:
  - id: can-1
    category: can
    position: [0.4, 0.4, 0.06]
    brand: coca-cola
    kind: diet coke
  - id: marker-1
    category: marker
    position: [-0.2, 0.2, 0.008]
    brand: sharpie
    state: cap off
  - id: pad-1
    category: sticky note pad
    position: [-0.35, 0.3, 0.008]
    brand: post-it
  - id: laptop-1
    category: laptop
    position: [0.0, 0.4, 0.01]
    brand: apple
    model: macbook
  - id: notebook-1
    category: notebook
    position: [-0.4, 0.5, 0.01]
    brand: moleskine
  - id: book-1
    category: book
    position: [-0.4, 0.65, 0.015]
    title: the great gatsby
    state: battered
  - id: pen-1
    category: pen
    position: [-0.15, 0.25, 0.005]
    brand: bic
    kind: biro
  - id: mouse-1
    category: mouse
    position: [0.28, 0.3, 0.02]
    brand: logitech
