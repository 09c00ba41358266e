name: r4a-chatty-prose-bedside
batch: "reading-r4a"
style: "chatty-prose"
description: >
  My mum's bedside table, bless her, always looks exactly the same, she's had
  the same routine for about thirty years now. Her reading glasses are folded
  on top of the library book she's been working through for what feels like
  months; it's a big hardback thriller and she says it's very slow going. There's
  a glass of water, which I change every night, and her little brown pill bottle
  right next to it, and she gets upset if that one is moved, so do put it back
  where it was. The alarm clock is at the back, the old wind-up kind with two
  bells, far too loud if you ask me. And there's a box of tissues on the left,
  nearly empty, I keep meaning to buy more.
requests:
  - text: "could you get her glasses"
    targets: [glasses-1]
  - text: "the library book"
    targets: [book-1]
  - text: "a glass of water"
    targets: [glass-1]
  - text: "her pills"
    targets: [bottle-1]
  - text: "the tissues"
    targets: [box-1]
objects:
  - id: book-1
    category: book
    position: [0.0, 0.3, 0.02]
    format: hardback
    kind: thriller
  - id: glasses-1
    category: reading glasses
    position: [0.0, 0.3, 0.05]
    rests_on: book-1
    state: folded
  - id: glass-1
    category: glass
    position: [0.2, 0.35, 0.06]
    contents: water
  - id: bottle-1
    category: pill bottle
    position: [0.28, 0.35, 0.04]
    color: brown
  - id: clock-1
    category: alarm clock
    position: [0.0, 0.6, 0.07]
    kind: wind-up
  - id: box-1
    category: box
    position: [-0.25, 0.4, 0.05]
    contents: tissues
    state: nearly empty
