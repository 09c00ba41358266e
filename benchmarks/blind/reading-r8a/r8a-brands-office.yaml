name: r8a-brands-office
batch: "reading-r8a"
style: "brands"
description: >
  My desk at work: MacBook in the middle, an opened can of Coke to its right, two Sharpies (one
  black, one red) and my Moleskine on the left. There's a copy of Thinking, Fast and Slow at the
  back that I've been pretending to read for months, a yellow pad of Post-its, and a Logitech mouse.
requests:
  - text: the red Sharpie
    targets: [marker-2]
  - text: grab me a marker
    targets: [marker-1, marker-2]
  - text: my Coke
    targets: [can-1]
  - text: pass me the Kahneman book
    targets: [book-1]
  - text: the Moleskine
    targets: [notebook-1]
  - text: the mouse
    targets: [mouse-1]
  - text: a Pepsi
    targets: []
objects:
  - {id: laptop-1, category: laptop, position: [0.00, 0.35, 0.01], brand: apple, model: macbook}
  - {id: can-1, category: can, position: [0.25, 0.35, 0.06], brand: coca-cola, state: opened}
  - {id: marker-1, category: marker, position: [-0.30, 0.25, 0.01], brand: sharpie, color: black}
  - {id: marker-2, category: marker, position: [-0.27, 0.25, 0.01], brand: sharpie, color: red}
  - {id: notebook-1, category: notebook, position: [-0.35, 0.40, 0.01], brand: moleskine}
  - {id: book-1, category: book, position: [0.00, 0.70, 0.02], title: "thinking, fast and slow"}
  - {id: sticky-notes-1, category: sticky notes, position: [-0.15, 0.15, 0.01], brand: post-it, color: yellow}
  - {id: mouse-1, category: mouse, position: [0.30, 0.20, 0.02], brand: logitech}
