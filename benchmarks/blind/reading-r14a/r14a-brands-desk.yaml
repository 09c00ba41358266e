name: r14a-brands-desk
batch: "reading-r14a"
style: "brands"
description: >
  Work desk: MacBook in the middle, a Logitech mouse to the right of it, and
  a can of Diet Coke behind the mouse. A black Sharpie and a pad of yellow
  Post-its on the left, next to my Moleskine. There's also a copy of
  "Thinking, Fast and Slow" with a bookmark about halfway through.
requests:
  - text: the Diet Coke
    targets: [can-1]
  - text: pass me the Sharpie
    targets: [marker-1]
  - text: a notebook
    targets: [notebook-1]
  - text: the Kahneman book
    targets: [book-1]
  - text: the Post-its
    targets: [pad-1]
  - text: grab me a Pepsi
    targets: []
objects:
  - id: laptop-1
    category: laptop
    position: [0.0, 0.40, 0.01]
    brand: apple
    model: macbook
  - id: mouse-1
    category: mouse
    position: [0.30, 0.30, 0.02]
    brand: logitech
  - id: can-1
    category: can
    position: [0.32, 0.50, 0.06]
    brand: coca-cola
    kind: diet
  - id: marker-1
    category: marker
    position: [-0.35, 0.25, 0.007]
    brand: sharpie
    color: black
  - id: pad-1
    category: sticky notes
    position: [-0.30, 0.35, 0.01]
    brand: post-it
    color: yellow
  - id: notebook-1
    category: notebook
    position: [-0.45, 0.35, 0.01]
    brand: moleskine
  - id: book-1
    category: book
    position: [-0.20, 0.60, 0.02]
    title: "thinking, fast and slow"
