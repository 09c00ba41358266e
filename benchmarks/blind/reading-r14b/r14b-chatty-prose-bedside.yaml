name: r14b-chatty-prose-bedside
batch: "reading-r14b"
style: "chatty-prose"
description: >-
  I'm writing this from bed because my back is acting up again, so bear with
  me. On the little bedside table there's my reading lamp, which my husband
  hates because it's too bright, and beside it a glass of water I poured around
  ten and still haven't touched. My reading glasses are sitting on top of the
  paperback I'm halfway through, a mystery, nothing fancy, and the hardback my
  book club picked is underneath the paperback, which tells you exactly how
  excited I am about it. There's a small dish with my two rings in it, the gold
  wedding band and the silver one with the green stone. My phone is charging on
  the right side, and the tube of hand cream and my pill box are squeezed in at
  the back. Oh, and a mug of chamomile tea that's gone completely cold while I
  was typing all this.
requests:
  - text: could you get my glasses
    targets: [glasses-1]
  - text: the hardback
    targets: [book-2]
  - text: hand me a ring
    targets: [ring-1, ring-2]
  - text: the silver ring
    targets: [ring-2]
  - text: my tea
    targets: [mug-1]
  - text: the book on top
    targets: [book-1]
  - text: the glass of water
    targets: [glass-1]
objects:
  - id: lamp-1
    category: lamp
    position: [-0.20, 0.40, 0.20]
    kind: reading
  - id: glass-1
    category: glass
    position: [-0.05, 0.30, 0.06]
    contents: water
  - id: book-2
    category: book
    position: [0.05, 0.15, 0.02]
    kind: hardback
  - id: book-1
    category: book
    position: [0.05, 0.15, 0.055]
    rests_on: book-2
    kind: paperback
    genre: mystery
  - id: glasses-1
    category: glasses
    position: [0.05, 0.15, 0.075]
    rests_on: book-1
    kind: reading
  - id: dish-1
    category: dish
    position: [-0.15, 0.12, 0.01]
    size: small
  - id: ring-1
    category: ring
    position: [-0.16, 0.12, 0.015]
    in: dish-1
    material: gold
    kind: wedding band
  - id: ring-2
    category: ring
    position: [-0.14, 0.12, 0.015]
    in: dish-1
    material: silver
    stone: green
  - id: phone-1
    category: phone
    position: [0.22, 0.25, 0.005]
    state: charging
  - id: tube-1
    category: tube
    position: [0.05, 0.45, 0.02]
    contents: hand cream
  - id: pill-box-1
    category: pill box
    position: [0.15, 0.45, 0.015]
  - id: mug-1
    category: mug
    position: [0.15, 0.30, 0.05]
    contents: chamomile tea
    state: cold
