name: r13b-chatty-prose-bedside
batch: "reading-r13b"
style: "chatty-prose"
description: >
  My bedside table is, and I'll admit this freely, where things go to die. There's
  the lamp, obviously, the one with the pleated shade my sister gave me when I
  moved in, and next to it a glass of water that's been there since I honestly
  couldn't tell you when. I've got two books on the go at the moment, piled up
  with the fat hardback on the bottom and the paperback on top of it, and my phone
  usually ends up balanced on top of the pair of them overnight, which it is right
  now. There's a little ceramic dish where my rings go, and there are two rings in
  it just now, a silver one and a gold one, plus a tube of hand cream that I swear
  I use every night. And at the back, the alarm clock, which I haven't set since
  before the pandemic.
requests:
  - text: pass me the paperback
    targets: [book-2]
  - text: my phone
    targets: [phone-1]
  - text: the gold ring
    targets: [ring-2]
  - text: could you get me one of my rings
    targets: [ring-1, ring-2]
  - text: the hand cream
    targets: [tube-1]
  - text: a book
    targets: [book-1, book-2]
objects:
  - id: lamp-1
    category: lamp
    position: [-0.15, 0.35, 0.18]
    shade: pleated
  - id: glass-1
    category: glass
    position: [0.00, 0.30, 0.06]
    contents: water
  - id: book-1
    category: book
    position: [0.15, 0.15, 0.025]
    kind: hardback
  - id: book-2
    category: book
    position: [0.15, 0.15, 0.06]
    rests_on: book-1
    kind: paperback
  - id: phone-1
    category: phone
    position: [0.15, 0.15, 0.08]
    rests_on: book-2
  - id: dish-1
    category: dish
    position: [-0.12, 0.12, 0.015]
    material: ceramic
  - id: ring-1
    category: ring
    position: [-0.13, 0.12, 0.02]
    in: dish-1
    color: silver
  - id: ring-2
    category: ring
    position: [-0.11, 0.12, 0.02]
    in: dish-1
    color: gold
  - id: tube-1
    category: tube
    position: [0.05, 0.12, 0.015]
    contents: hand cream
  - id: clock-1
    category: alarm clock
    position: [0.10, 0.40, 0.05]
