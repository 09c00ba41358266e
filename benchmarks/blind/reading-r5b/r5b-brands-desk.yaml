name: r5b-brands-desk
batch: "reading-r5b"
style: "brands"
description: >
  Desk: a can of Coke, a black Sharpie, two Post-it pads, my MacBook, a
  Moleskine notebook, a copy of Thinking, Fast and Slow, and the Logitech mouse.
requests:
  - text: the Coke
    targets: [can-1]
  - text: pass me a Post-it pad
    targets: [pad-1, pad-2]
  - text: the Sharpie
    targets: [marker-1]
  - text: the Kahneman book
    targets: [book-1]
  - text: a marker
    targets: [marker-1]
  - text: a Pepsi
    targets: []
  - text: my Moleskine
    targets: [notebook-1]
objects:
  - {id: can-1, category: can, position: [0.40, 0.30, 0.06], brand: coca-cola}
  - {id: marker-1, category: marker, position: [0.20, 0.12, 0.01], brand: sharpie, color: black}
  - {id: pad-1, category: sticky note pad, position: [-0.30, 0.15, 0.01], brand: post-it}
  - {id: pad-2, category: sticky note pad, position: [-0.22, 0.15, 0.01], brand: post-it}
  - {id: laptop-1, category: laptop, position: [0.00, 0.35, 0.01], brand: apple, model: macbook}
  - {id: notebook-1, category: notebook, position: [-0.40, 0.35, 0.01], brand: moleskine}
  - {id: book-1, category: book, position: [-0.35, 0.50, 0.02], title: "thinking, fast and slow"}
  - {id: mouse-1, category: mouse, position: [0.30, 0.15, 0.02], brand: logitech}
