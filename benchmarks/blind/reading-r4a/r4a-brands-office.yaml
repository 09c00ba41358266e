name: r4a-brands-office
batch: "reading-r4a"
style: "brands"
description: >
  My desk right now: MacBook Air, closed, with a Sharpie lying on the lid. A pad
  of Post-its, the neon orange ones. A can of Red Bull, opened, and a bottle of
  Evian behind it. My copy of Thinking, Fast and Slow and a black Moleskine on
  the left. A Logitech mouse on the right and two Bic biros, one blue, one red.
requests:
  - text: "pass me the Sharpie"
    targets: [marker-1]
  - text: "a Bic"
    targets: [pen-1, pen-2]
  - text: "the Red Bull"
    targets: [can-1]
  - text: "Thinking, Fast and Slow"
    targets: [book-1]
  - text: "the laptop"
    targets: [laptop-1]
  - text: "something to write with"
    targets: [marker-1, pen-1, pen-2]
objects:
  - id: laptop-1
    category: laptop
    position: [0.0, 0.45, 0.01]
    brand: macbook air
    state: closed
  - id: marker-1
    category: marker
    position: [0.0, 0.45, 0.03]
    rests_on: laptop-1
    brand: sharpie
  - id: postit-1
    category: sticky notes
    position: [-0.15, 0.2, 0.01]
    brand: post-it
    color: neon orange
  - id: can-1
    category: can
    position: [0.35, 0.45, 0.06]
    brand: red bull
    state: opened
  - id: bottle-1
    category: bottle
    position: [0.38, 0.6, 0.11]
    brand: evian
  - id: book-1
    category: book
    position: [-0.4, 0.45, 0.02]
    title: "thinking, fast and slow"
  - id: notebook-1
    category: notebook
    position: [-0.4, 0.25, 0.01]
    brand: moleskine
    color: black
  - id: mouse-1
    category: mouse
    position: [0.45, 0.25, 0.02]
    brand: logitech
  - id: pen-1
    category: pen
    position: [0.15, 0.15, 0.005]
    brand: bic
    color: blue
  - id: pen-2
    category: pen
    position: [0.2, 0.15, 0.005]
    brand: bic
    color: red
