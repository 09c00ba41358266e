name: r7b-chatty-prose-bedside
batch: "reading-r7b"
style: "chatty-prose"
description: >
  My bedside table is tiny, so I honestly don't know how I fit this much on
  it. The lamp is at the back, the little green one I found at a flea market
  in Lisbon years ago, and I still love it. In front of the lamp there's a
  glass of water, which I fill every night and never actually drink, and my
  phone charging next to it. I've got two books on the go at the moment: a
  thick hardback on the bottom and a paperback on top of it, which I'm
  enjoying far more, to be honest. There's also a tube of hand cream, my
  earplugs in their little case, and my watch, which is the very last thing I
  take off before the light goes out.
requests:
  - text: the book on top
    targets: [book-2]
  - text: hand me the hardback
    targets: [book-1]
  - text: a book
    targets: [book-1, book-2]
  - text: my phone
    targets: [phone-1]
  - text: the hand cream
    targets: [tube-1]
  - text: could I have the water
    targets: [glass-1]
objects:
  - id: lamp-1
    category: lamp
    position: [0.0, 0.35, 0.15]
    color: green
  - id: glass-1
    category: glass
    position: [-0.05, 0.20, 0.05]
    contents: water
  - id: phone-1
    category: phone
    position: [0.08, 0.20, 0.005]
    state: charging
  - id: book-1
    category: book
    position: [-0.18, 0.12, 0.02]
    kind: hardback
  - id: book-2
    category: book
    position: [-0.18, 0.12, 0.05]
    rests_on: book-1
    kind: paperback
  - id: tube-1
    category: tube
    position: [0.18, 0.10, 0.015]
    contents: hand cream
  - id: case-1
    category: case
    position: [0.15, 0.30, 0.01]
    contents: earplugs
  - id: watch-1
    category: watch
    position: [0.05, 0.06, 0.01]
