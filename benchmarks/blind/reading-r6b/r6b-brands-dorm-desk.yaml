name: r6b-brands-dorm-desk
batch: "reading-r6b"
style: "brands"
description: >
  My desk right now: a can of Coke, half drunk, next to my MacBook; a black
  Sharpie and a yellow Stabilo highlighter in front of the laptop; my Moleskine
  notebook on the left with a copy of Sapiens by Yuval Noah Harari on top of it;
  a bottle of Evian at the back; and my AirPods in their case by the Coke.
requests:
  - text: the Coke
    targets: [can-1]
  - text: hand me the Sharpie
    targets: [marker-1]
  - text: my Moleskine
    targets: [notebook-1]
  - text: the Harari book
    targets: [book-1]
  - text: something to drink
    targets: [can-1, bottle-1]
  - text: my AirPods
    targets: [airpods-1]
objects:
  - id: laptop-1
    category: laptop
    position: [0.05, 0.40, 0.01]
    brand: apple
    product: macbook
  - id: can-1
    category: can
    position: [0.35, 0.40, 0.06]
    brand: coca-cola
    state: half drunk
  - id: airpods-1
    category: earbuds
    position: [0.40, 0.30, 0.015]
    brand: apple
    product: airpods
  - id: marker-1
    category: marker
    position: [0.00, 0.15, 0.007]
    brand: sharpie
    color: black
  - id: highlighter-1
    category: highlighter
    position: [0.08, 0.15, 0.008]
    brand: stabilo
    color: yellow
  - id: notebook-1
    category: notebook
    position: [-0.40, 0.30, 0.01]
    brand: moleskine
  - id: book-1
    category: book
    position: [-0.40, 0.30, 0.035]
    rests_on: notebook-1
    title: sapiens
    author: yuval noah harari
  - id: bottle-1
    category: bottle
    position: [0.10, 0.65, 0.12]
    brand: evian
