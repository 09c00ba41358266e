name: r10a-brands-office
batch: "reading-r10a"
style: "brands"
description: >
  My desk at work: a can of Coke, a black Sharpie, my Moleskine notebook, a copy of Thinking,
  Fast and Slow by Daniel Kahneman, two Bic biros (one blue, one red), an Apple laptop, a
  Post-it pad and a Logitech mouse.
requests:
  - text: grab me the Coke
    targets: [can-1]
  - text: a Bic
    targets: [pen-1, pen-2]
  - text: the Kahneman book
    targets: [book-1]
  - text: something to write with
    targets: [marker-1, pen-1, pen-2]
  - text: the Sharpie
    targets: [marker-1]
  - text: is there a Pepsi
    targets: []
  - text: the red biro
    targets: [pen-2]
objects:
  - id: can-1
    category: can
    position: [0.45, 0.55, 0.06]
    brand: coca-cola
  - id: marker-1
    category: marker
    position: [-0.2, 0.2, 0.007]
    brand: sharpie
    color: black
  - id: notebook-1
    category: notebook
    position: [-0.35, 0.35, 0.01]
    brand: moleskine
  - id: book-1
    category: book
    position: [-0.4, 0.6, 0.02]
    title: "thinking, fast and slow"
    author: daniel kahneman
  - id: pen-1
    category: pen
    position: [-0.15, 0.25, 0.005]
    brand: bic
    color: blue
  - id: pen-2
    category: pen
    position: [-0.12, 0.27, 0.005]
    brand: bic
    color: red
  - id: laptop-1
    category: laptop
    position: [0.0, 0.45, 0.01]
    brand: apple
  - id: pad-1
    category: sticky note pad
    position: [0.2, 0.2, 0.005]
    brand: post-it
  - id: mouse-1
    category: mouse
    position: [0.3, 0.3, 0.02]
    brand: logitech
