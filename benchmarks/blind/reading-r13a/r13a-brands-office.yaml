name: r13a-brands-office
batch: "reading-r13a"
style: "brands"
description: >
  Work desk: a half-drunk can of Diet Coke next to my MacBook, which is closed.
  A black Sharpie and a yellow Stabilo highlighter are by the keyboard tray, my
  Moleskine is open on the right, and there's a copy of Thinking, Fast and Slow
  under the Logitech mouse. Also a tube of Pringles, sour cream and onion,
  which I should not be eating at 10am.
requests:
  - text: "the Sharpie"
    targets: [marker-1]
  - text: "something to write with"
    targets: [marker-1, highlighter-1]
  - text: "the Kahneman book"
    targets: [book-1]
  - text: "pass me the Pringles"
    targets: [tube-1]
  - text: "my coke"
    targets: [can-1]
  - text: "the Moleskine"
    targets: [notebook-1]
objects:
  - id: can-1
    category: can
    position: [-0.35, 0.40, 0.06]
    brand: diet coke
    state: half drunk
  - id: laptop-1
    category: laptop
    position: [-0.05, 0.45, 0.01]
    brand: macbook
    state: closed
  - id: marker-1
    category: marker
    position: [-0.10, 0.15, 0.01]
    brand: sharpie
    color: black
  - id: highlighter-1
    category: highlighter
    position: [-0.05, 0.15, 0.01]
    brand: stabilo
    color: yellow
  - id: notebook-1
    category: notebook
    position: [0.40, 0.30, 0.01]
    brand: moleskine
    state: open
  - id: book-1
    category: book
    position: [0.20, 0.20, 0.015]
    title: "thinking, fast and slow"
  - id: mouse-1
    category: mouse
    position: [0.20, 0.20, 0.045]
    rests_on: book-1
    brand: logitech
  - id: tube-1
    category: tube
    position: [0.45, 0.60, 0.12]
    brand: pringles
    flavor: sour cream and onion
