name: r9a-chatty-prose-bedside
batch: "reading-r9a"
style: "chatty-prose"
description: >
  So my bedside table, right, it's tiny, and I keep meaning to tidy it but you know how it is when
  you work nights. There's the lamp at the back, obviously, and in front of that my glasses case,
  the black one, though my glasses are probably on my head as usual. I've got two books going at
  once, which my mum says is a terrible habit — the thick one with the red cover is on top of the
  thin paperback. There's a glass of water from last night that I really should tip out, and a
  little pot of hand cream, lavender I think, a gift from work. My phone's usually there too,
  charging, face down. Oh and a hair tie, blue, somewhere near the edge where it'll fall off.
requests:
  - text: the book on top
    targets: [book-1]
  - text: the paperback
    targets: [book-2]
  - text: my phone
    targets: [phone-1]
  - text: a book
    targets: [book-1, book-2]
  - text: the hand cream
    targets: [pot-1]
  - text: hair tie please
    targets: [tie-1]
objects:
  - id: lamp-1
    category: lamp
    position: [0.0, 0.35, 0.20]
  - id: case-1
    category: glasses case
    position: [0.0, 0.22, 0.02]
    color: black
  - id: book-2
    category: book
    position: [-0.15, 0.15, 0.01]
    kind: paperback
    size: 1
  - id: book-1
    category: book
    position: [-0.15, 0.15, 0.04]
    rests_on: book-2
    color: red
    size: 2
  - id: glass-1
    category: glass
    position: [0.15, 0.20, 0.06]
    contents: water
  - id: pot-1
    category: pot
    position: [0.12, 0.08, 0.02]
    contents: hand cream
    scent: lavender
  - id: phone-1
    category: phone
    position: [0.18, 0.30, 0.01]
    state: face down
  - id: tie-1
    category: hair tie
    position: [0.20, 0.03, 0.01]
    color: blue
