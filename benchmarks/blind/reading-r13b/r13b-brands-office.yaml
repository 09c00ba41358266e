name: r13b-brands-office
batch: "reading-r13b"
style: "brands"
description: >
  My desk right now: a half-drunk can of Coke next to my MacBook, a black Sharpie
  and a yellow Stabilo highlighter lying in front of the laptop, my copy of
  Thinking, Fast and Slow face down on the right, a bottle of Evian at the back,
  and a pad of Post-its stuck to the edge of the desk on the left.
requests:
  - text: pass me the Coke
    targets: [can-1]
  - text: the Sharpie
    targets: [marker-1]
  - text: something to write with
    targets: [marker-1, highlighter-1]
  - text: my book
    targets: [book-1]
  - text: the water
    targets: [bottle-1]
  - text: a can of Red Bull
    targets: []
  - text: the Post-its
    targets: [pad-1]
objects:
  - id: can-1
    category: can
    position: [-0.30, 0.40, 0.06]
    brand: coca-cola
    state: half-drunk
  - id: laptop-1
    category: laptop
    position: [0.00, 0.45, 0.01]
    brand: apple
    model: macbook
  - id: marker-1
    category: marker
    position: [-0.05, 0.20, 0.01]
    brand: sharpie
    color: black
  - id: highlighter-1
    category: highlighter
    position: [0.05, 0.20, 0.01]
    brand: stabilo
    color: yellow
  - id: book-1
    category: book
    position: [0.40, 0.30, 0.02]
    title: thinking, fast and slow
    state: face down
  - id: bottle-1
    category: bottle
    position: [0.20, 0.70, 0.12]
    brand: evian
  - id: pad-1
    category: sticky note pad
    position: [-0.55, 0.20, 0.01]
    brand: post-it
