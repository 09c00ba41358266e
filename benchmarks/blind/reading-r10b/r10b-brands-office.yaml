name: r10b-brands-office
batch: "reading-r10b"
style: "brands"
description: >
  My desk right now: the MacBook in the middle with my AirPods case next to
  it, a black Sharpie, two Bic biros (one blue, one red), a Moleskine, a
  yellow Post-it pad, my dog-eared copy of Thinking, Fast and Slow, and a
  Starbucks cup that's been there since yesterday.
requests:
  - text: the Sharpie
    targets: [marker-1]
  - text: lend me a Bic
    targets: [pen-1, pen-2]
  - text: the Kahneman book
    targets: [book-1]
  - text: hand me something made by Apple
    targets: [laptop-1, case-1]
  - text: the Moleskine
    targets: [notebook-1]
  - text: the red biro
    targets: [pen-2]
  - text: my Starbucks
    targets: [cup-1]
objects:
  - id: laptop-1
    category: laptop
    position: [0.0, 0.5, 0.01]
    brand: apple
    model: macbook
  - id: case-1
    category: earbuds case
    position: [0.25, 0.5, 0.015]
    brand: apple
    model: airpods
  - id: marker-1
    category: marker
    position: [-0.3, 0.2, 0.01]
    brand: sharpie
    color: black
  - id: pen-1
    category: pen
    position: [-0.2, 0.2, 0.005]
    brand: bic
    color: blue
  - id: pen-2
    category: pen
    position: [-0.17, 0.22, 0.005]
    brand: bic
    color: red
  - id: notebook-1
    category: notebook
    position: [0.3, 0.2, 0.01]
    brand: moleskine
  - id: notes-1
    category: sticky notes
    position: [0.15, 0.15, 0.005]
    brand: post-it
    color: yellow
  - id: book-1
    category: book
    position: [-0.4, 0.5, 0.02]
    title: thinking, fast and slow
    state: dog-eared
  - id: cup-1
    category: cup
    position: [0.45, 0.35, 0.07]
    brand: starbucks
