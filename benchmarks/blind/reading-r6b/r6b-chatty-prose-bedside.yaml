name: r6b-chatty-prose-bedside
batch: "reading-r6b"
style: "chatty-prose"
description: >
  My bedside table is tiny, and honestly it's mostly a landing spot for whatever
  I happen to be holding when I get sleepy. There's the lamp at the back,
  obviously, the one with the mustard-yellow shade that Tom pretends not to hate.
  In front of it on the left is a glass of water I poured last night and never
  touched, and my phone is lying face up next to it, charging, because I'm a
  terrible person who scrolls in bed. The paperback I'm halfway through, a crime
  novel my neighbour lent me ages ago, is face down on the right so I don't lose
  my page, and my reading glasses are sitting on top of it. Then there's a tube
  of hand cream near the front and two hair ties, a black one and a pink one,
  that I keep meaning to put back in the drawer and never do.
requests:
  - text: my glasses
    targets: [glasses-1]
  - text: the book I'm reading
    targets: [book-1]
  - text: a hair tie
    targets: [tie-1, tie-2]
  - text: the pink one
    targets: [tie-2]
  - text: can you pass me the water
    targets: [glass-1]
  - text: my phone
    targets: [phone-1]
objects:
  - id: lamp-1
    category: lamp
    position: [0.00, 0.35, 0.20]
    shade: mustard-yellow
  - id: glass-1
    category: glass
    position: [-0.12, 0.20, 0.06]
    contents: water
  - id: phone-1
    category: phone
    position: [-0.02, 0.17, 0.005]
    state: charging
  - id: book-1
    category: book
    position: [0.18, 0.18, 0.015]
    kind: paperback
    genre: crime novel
  - id: glasses-1
    category: reading glasses
    position: [0.18, 0.18, 0.04]
    rests_on: book-1
  - id: tube-1
    category: tube
    position: [0.05, 0.05, 0.015]
    contents: hand cream
  - id: tie-1
    category: hair tie
    position: [-0.15, 0.06, 0.003]
    color: black
  - id: tie-2
    category: hair tie
    position: [-0.10, 0.05, 0.003]
    color: pink
