name: r14b-brands-office
batch: "reading-r14b"
style: "brands"
description: >-
  On my desk right now: a can of Coke Zero, about half drunk, a black Sharpie and
  a yellow Stabilo highlighter, my MacBook with a Logitech mouse next to it on
  the right, a Moleskine notebook, and my copy of Atomic Habits underneath the
  Moleskine. There's also a bottle of Advil at the back.
requests:
  - text: pass me the Sharpie
    targets: [marker-1]
  - text: my Coke
    targets: [can-1]
  - text: the book
    targets: [book-1]
  - text: I need the Advil
    targets: [bottle-1]
  - text: the Moleskine
    targets: [notebook-1]
  - text: the mouse
    targets: [mouse-1]
objects:
  - id: can-1
    category: can
    position: [0.40, 0.35, 0.06]
    brand: coca-cola
    kind: coke zero
    state: half drunk
  - id: marker-1
    category: marker
    position: [-0.20, 0.15, 0.01]
    brand: sharpie
    color: black
  - id: highlighter-1
    category: highlighter
    position: [-0.15, 0.15, 0.01]
    brand: stabilo
    color: yellow
  - id: laptop-1
    category: laptop
    position: [0.00, 0.40, 0.01]
    brand: macbook
  - id: mouse-1
    category: mouse
    position: [0.25, 0.35, 0.02]
    brand: logitech
  - id: book-1
    category: book
    position: [-0.35, 0.35, 0.02]
    title: atomic habits
  - id: notebook-1
    category: notebook
    position: [-0.35, 0.35, 0.05]
    rests_on: book-1
    brand: moleskine
  - id: bottle-1
    category: bottle
    position: [0.20, 0.65, 0.05]
    brand: advil
