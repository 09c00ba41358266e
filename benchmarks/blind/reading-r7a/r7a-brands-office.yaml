name: r7a-brands-office
batch: "reading-r7a"
style: "brands"
description: >
  On the desk: my MacBook, a black Sharpie and a red Sharpie, a yellow pad of Post-its, a Moleskine notebook, and a copy of The Great Gatsby with a Starbucks cup sitting on top of it.
requests:
  - text: hand me a Sharpie
    targets: [marker-1, marker-2]
  - text: the red marker
    targets: [marker-2]
  - text: the Gatsby book
    targets: [book-1]
  - text: pass me the Post-its
    targets: [notes-1]
  - text: my Starbucks
    targets: [cup-1]
  - text: the Moleskine
    targets: [notebook-1]
objects:
  - id: laptop-1
    category: laptop
    brand: apple
    model: macbook
    position: [0.00, 0.40, 0.01]
  - id: marker-1
    category: marker
    brand: sharpie
    color: black
    position: [-0.35, 0.15, 0.01]
  - id: marker-2
    category: marker
    brand: sharpie
    color: red
    position: [-0.30, 0.17, 0.01]
  - id: notes-1
    category: sticky notes
    brand: post-it
    color: yellow
    position: [-0.40, 0.40, 0.01]
  - id: notebook-1
    category: notebook
    brand: moleskine
    position: [0.35, 0.20, 0.01]
  - id: book-1
    category: book
    title: the great gatsby
    position: [0.40, 0.50, 0.015]
  - id: cup-1
    category: cup
    brand: starbucks
    position: [0.40, 0.50, 0.10]
    rests_on: book-1
