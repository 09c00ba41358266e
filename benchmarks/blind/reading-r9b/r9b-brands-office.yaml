name: r9b-brands-office
batch: "reading-r9b"
style: "brands"
description: >
  On my desk: a can of Diet Coke, a black Sharpie, a yellow pad of Post-its, my iPhone, and a
  copy of Thinking, Fast and Slow with a Moleskine notebook on top of it. There's also a Bic pen.
requests:
  - text: the Coke
    targets: [can-1]
  - text: hand me the Sharpie
    targets: [marker-1]
  - text: something to write with
    targets: [marker-1, pen-1]
  - text: the Kahneman book
    targets: [book-1]
  - text: my Moleskine
    targets: [notebook-1]
objects:
  - {id: can-1, category: can, brand: diet coke, position: [-0.35, 0.35, 0.06]}
  - {id: marker-1, category: marker, brand: sharpie, color: black, position: [-0.15, 0.15, 0.01]}
  - {id: notes-1, category: sticky notes, brand: post-it, color: yellow, position: [0.0, 0.15, 0.01]}
  - {id: phone-1, category: phone, brand: iphone, position: [0.3, 0.15, 0.01]}
  - {id: book-1, category: book, title: "thinking, fast and slow", position: [0.2, 0.45, 0.02]}
  - {id: notebook-1, category: notebook, brand: moleskine, rests_on: book-1, position: [0.2, 0.45, 0.05]}
  - {id: pen-1, category: pen, brand: bic, position: [-0.05, 0.1, 0.01]}
