name: r8b-brands-office
batch: "reading-r8b"
style: "brands"
description: >
  My desk: MacBook Air in the middle, a Logitech mouse to the right of it, a
  black Sharpie and two yellow Stabilo highlighters in front. Moleskine
  notebook on the left with a pad of Post-its stuck to its cover. My copy of
  Thinking, Fast and Slow is at the back and there's a can of Red Bull next to
  it, half drunk.
requests:
  - text: the Sharpie
    targets: [marker-1]
  - text: a highlighter
    targets: [highlighter-1, highlighter-2]
  - text: something to write with
    targets: [marker-1, highlighter-1, highlighter-2]
  - text: the Kahneman book
    targets: [book-1]
  - text: my energy drink
    targets: [can-1]
  - text: the Moleskine
    targets: [notebook-1]
  - text: the post-its
    targets: [notepad-1]
objects:
  - id: laptop-1
    category: laptop
    brand: macbook air
    position: [0.0, 0.4, 0.01]
  - id: mouse-1
    category: mouse
    brand: logitech
    position: [0.3, 0.4, 0.02]
  - id: marker-1
    category: marker
    brand: sharpie
    color: black
    position: [-0.05, 0.12, 0.008]
  - id: highlighter-1
    category: highlighter
    brand: stabilo
    color: yellow
    position: [0.05, 0.12, 0.01]
  - id: highlighter-2
    category: highlighter
    brand: stabilo
    color: yellow
    position: [0.1, 0.12, 0.01]
  - id: notebook-1
    category: notebook
    brand: moleskine
    position: [-0.35, 0.35, 0.01]
  - id: notepad-1
    category: sticky note pad
    brand: post-it
    rests_on: notebook-1
    position: [-0.35, 0.35, 0.025]
  - id: book-1
    category: book
    title: "thinking, fast and slow"
    position: [-0.15, 0.65, 0.02]
  - id: can-1
    category: can
    brand: red bull
    state: half drunk
    position: [0.0, 0.68, 0.06]
