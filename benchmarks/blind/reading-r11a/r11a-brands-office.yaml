name: r11a-brands-office
batch: "reading-r11a"
style: "brands"
description: >
  My desk right now: a can of Diet Coke I opened about an hour ago, a black Sharpie and
  a yellow Stabilo highlighter, my MacBook, and a copy of Thinking, Fast and Slow that
  I've been meaning to finish since March. There's half a KitKat by the keyboard, and my
  Moleskine is underneath the MacBook.
requests:
  - text: "the Sharpie"
    targets: [marker-1]
  - text: "pass me my Coke"
    targets: [can-1]
  - text: "the book"
    targets: [book-1]
  - text: "the Moleskine"
    targets: [notebook-1]
  - text: "something to write with"
    targets: [marker-1, highlighter-1]
  - text: "the KitKat"
    targets: [chocolate-1]
objects:
  - id: can-1
    category: can
    position: [0.4, 0.45, 0.06]
    brand: coca-cola
    flavor: diet
    state: open
  - id: marker-1
    category: marker
    position: [0.3, 0.2, 0.008]
    brand: sharpie
    color: black
  - id: highlighter-1
    category: highlighter
    position: [0.36, 0.2, 0.008]
    brand: stabilo
    color: yellow
  - id: notebook-1
    category: notebook
    position: [0.0, 0.45, 0.008]
    brand: moleskine
  - id: laptop-1
    category: laptop
    position: [0.0, 0.45, 0.025]
    rests_on: notebook-1
    brand: apple
    model: macbook
  - id: book-1
    category: book
    position: [-0.4, 0.5, 0.02]
    title: "thinking, fast and slow"
  - id: chocolate-1
    category: chocolate bar
    position: [0.15, 0.25, 0.008]
    brand: kitkat
    state: half eaten
