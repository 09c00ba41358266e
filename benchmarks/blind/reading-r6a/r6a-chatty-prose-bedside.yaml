name: r6a-chatty-prose-bedside
batch: "reading-r6a"
style: "chatty-prose"
description: >
  My side of the bed is where things go to die, according to my partner, and honestly she isn't
  wrong. The lamp is at the back, and in front of it there's a glass of water from, um, Tuesday?
  Could be Wednesday. On the left I've got the library book at the bottom, a big hardback that's
  already two weeks overdue, and my paperback sitting on top of it because I keep picking that one
  up instead. There's a little ceramic dish on the right with my wedding ring and the silver ring
  my sister gave me in it, I take them off before bed. Then the phone charger, trailing off the
  front edge, a tube of hand cream, and the old alarm clock in the back corner, which doesn't
  actually work but I like the look of it. And no, my reading glasses aren't there, I've checked
  twice.
requests:
  - text: "the library book"
    targets: [book-1]
  - text: "a book"
    targets: [book-1, book-2]
  - text: "my wedding ring"
    targets: [ring-1]
  - text: "can you pass me a ring"
    targets: [ring-1, ring-2]
  - text: "the hand cream"
    targets: [tube-1]
  - text: "my reading glasses"
    targets: []
  - text: "the water"
    targets: [glass-1]
objects:
  - id: lamp-1
    category: lamp
    position: [0.0, 0.32, 0.2]
  - id: glass-1
    category: glass
    position: [0.0, 0.18, 0.06]
    contents: water
  - id: book-1
    category: book
    position: [-0.15, 0.15, 0.02]
    kind: library
    cover: hardback
    size: big
    state: overdue
  - id: book-2
    category: book
    position: [-0.15, 0.15, 0.05]
    rests_on: book-1
    kind: paperback
  - id: dish-1
    category: dish
    position: [0.15, 0.15, 0.01]
    material: ceramic
    size: little
  - id: ring-1
    category: ring
    position: [0.14, 0.15, 0.012]
    in: dish-1
    kind: wedding
  - id: ring-2
    category: ring
    position: [0.16, 0.16, 0.012]
    in: dish-1
    color: silver
  - id: charger-1
    category: phone charger
    position: [0.1, 0.03, 0.005]
  - id: tube-1
    category: tube
    position: [0.12, 0.3, 0.015]
    contents: hand cream
  - id: clock-1
    category: alarm clock
    position: [-0.18, 0.33, 0.05]
    age: old
    state: not working
