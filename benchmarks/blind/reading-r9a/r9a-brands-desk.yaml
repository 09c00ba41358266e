name: r9a-brands-desk
batch: "reading-r9a"
style: "brands"
description: >
  My desk: MacBook in the middle, a black Sharpie and a yellow Post-it pad by the keyboard, a Moleskine
  notebook, a copy of The Hobbit with a bookmark in it, a bottle of Evian and an old Nokia phone. There's
  also a pack of Bic biros, and one loose Bic, a blue one.
requests:
  - text: the Sharpie
    targets: [marker-1]
  - text: the Hobbit
    targets: [book-1]
  - text: the water
    targets: [bottle-1]
  - text: a Bic
    targets: [pen-1, pack-1]
  - text: the Post-its
    targets: [pad-1]
  - text: the notebook
    targets: [notebook-1]
  - text: my iPhone
    targets: []
objects:
  - id: laptop-1
    category: laptop
    position: [0.0, 0.40, 0.01]
    brand: macbook
  - id: keyboard-1
    category: keyboard
    position: [0.0, 0.20, 0.01]
  - id: marker-1
    category: marker
    position: [0.25, 0.18, 0.01]
    brand: sharpie
    color: black
  - id: pad-1
    category: sticky note pad
    position: [0.30, 0.22, 0.01]
    brand: post-it
    color: yellow
  - id: notebook-1
    category: notebook
    position: [-0.35, 0.25, 0.01]
    brand: moleskine
  - id: book-1
    category: book
    position: [-0.40, 0.45, 0.02]
    title: the hobbit
  - id: bottle-1
    category: bottle
    position: [0.45, 0.45, 0.12]
    brand: evian
  - id: phone-1
    category: phone
    position: [0.40, 0.10, 0.01]
    brand: nokia
    state: old
  - id: pack-1
    category: pack of pens
    position: [-0.20, 0.10, 0.01]
    brand: bic
  - id: pen-1
    category: pen
    position: [-0.10, 0.10, 0.01]
    brand: bic
    color: blue
