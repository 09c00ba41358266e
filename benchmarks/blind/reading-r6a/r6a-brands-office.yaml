name: r6a-brands-office
batch: "reading-r6a"
style: "brands"
description: >
  On the desk: a can of Coke, half drunk, a black Sharpie, my Moleskine, the MacBook, a pad of
  yellow Post-its, a blue Bic, my AirPods case and a copy of Thinking, Fast and Slow.
requests:
  - text: "the Coke"
    targets: [can-1]
  - text: "something to write with"
    targets: [marker-1, pen-1]
  - text: "the Kahneman book"
    targets: [book-1]
  - text: "my AirPods"
    targets: [case-1]
  - text: "the Moleskine"
    targets: [notebook-1]
  - text: "the Post-its"
    targets: [pad-1]
objects:
  - id: can-1
    category: can
    position: [0.4, 0.5, 0.06]
    brand: coca-cola
    state: half drunk
  - id: marker-1
    category: marker
    position: [0.2, 0.2, 0.007]
    brand: sharpie
    color: black
  - id: notebook-1
    category: notebook
    position: [-0.35, 0.3, 0.01]
    brand: moleskine
  - id: laptop-1
    category: laptop
    position: [0.0, 0.5, 0.01]
    brand: apple
    model: macbook
  - id: pad-1
    category: pad
    position: [-0.2, 0.15, 0.005]
    brand: post-it
    color: yellow
  - id: pen-1
    category: pen
    position: [0.25, 0.22, 0.005]
    brand: bic
    color: blue
  - id: case-1
    category: case
    position: [0.35, 0.2, 0.012]
    brand: airpods
  - id: book-1
    category: book
    position: [-0.4, 0.6, 0.02]
    title: "thinking, fast and slow"
