name: r12a-chatty-prose-bedside
batch: "reading-r12a"
style: "chatty-prose"
description: >
  My bedside table is honestly the one place in the house I let myself be
  messy, so forgive it. There's the lamp, obviously, a little brass one I found
  at a flea market in Lisbon years ago when we still travelled. Next to the
  lamp I've got two books stacked up: the one underneath is a thick hardback
  I've been "reading" since March, and on top of it is a paperback my friend
  Jo lent me, which I really do need to give back before she starts asking. A
  glass of water, half drunk as usual, and my phone, which is charging. Oh, and
  the hand cream, and the little dish where I drop my rings at night; there are
  two in it right now, my wedding ring and a plain silver one.
requests:
  - text: bring me the book on top
    targets: [book-2]
  - text: I want the hardback
    targets: [book-1]
  - text: my phone please
    targets: [phone-1]
  - text: pass me a ring
    targets: [ring-1, ring-2]
  - text: my wedding ring
    targets: [ring-1]
  - text: the glass of water
    targets: [glass-1]
objects:
  - id: lamp-1
    category: lamp
    position: [-0.12, 0.3, 0.18]
    material: brass
  - id: book-1
    category: book
    position: [0.08, 0.3, 0.02]
    kind: hardback
    state: thick
  - id: book-2
    category: book
    position: [0.08, 0.3, 0.047]
    rests_on: book-1
    kind: paperback
  - id: glass-1
    category: glass
    position: [0.15, 0.12, 0.05]
    contents: water
    state: half drunk
  - id: phone-1
    category: phone
    position: [-0.05, 0.1, 0.005]
    state: charging
  - id: handcream-1
    category: hand cream
    position: [0.18, 0.22, 0.03]
  - id: dish-1
    category: dish
    position: [-0.16, 0.1, 0.01]
  - id: ring-1
    category: ring
    position: [-0.17, 0.1, 0.015]
    in: dish-1
    kind: wedding ring
  - id: ring-2
    category: ring
    position: [-0.15, 0.11, 0.015]
    in: dish-1
    color: silver
