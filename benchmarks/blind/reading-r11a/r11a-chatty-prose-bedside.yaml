name: r11a-chatty-prose-bedside
batch: "reading-r11a"
style: "chatty-prose"
description: >
  My bedside table, right, let me think. I read in bed most nights, so there's
  always a paperback lying face down on it, and at the moment it's a detective thing
  my neighbour lent me, though I keep losing track of who the murderer is supposed
  to be. My reading glasses are folded on top of the book, because that's where I
  leave them so I don't sit on them again like last winter (never again, forty quid
  that cost me). There's a glass of water at the back that I never actually drink,
  and a mug of tea from this morning that must be stone cold by now, the blue one
  with the little birds on it that my daughter got me. My phone's on charge at the
  front, right near the edge, which my husband says is just asking for trouble. Oh,
  and a tube of hand cream, plus two hair ties, one black and one a sort of
  pinky-beige, which float about wherever they like.
requests:
  - text: "pass me my reading glasses"
    targets: [glasses-1]
  - text: "the book I'm reading"
    targets: [book-1]
  - text: "my tea"
    targets: [mug-1]
  - text: "a hair tie"
    targets: [hairtie-1, hairtie-2]
  - text: "the black hair tie"
    targets: [hairtie-1]
  - text: "some water"
    targets: [glass-1]
  - text: "the hand cream"
    targets: [tube-1]
objects:
  - id: book-1
    category: book
    position: [0.0, 0.3, 0.012]
    kind: paperback
    genre: detective
    state: face down
  - id: glasses-1
    category: reading glasses
    position: [0.0, 0.3, 0.035]
    rests_on: book-1
    state: folded
  - id: glass-1
    category: glass
    position: [-0.1, 0.45, 0.06]
    contents: water
  - id: mug-1
    category: mug
    position: [0.15, 0.35, 0.05]
    color: blue
    pattern: birds
    contents: tea
    state: cold
  - id: phone-1
    category: phone
    position: [-0.05, 0.05, 0.005]
    state: charging
  - id: tube-1
    category: tube
    position: [0.18, 0.15, 0.015]
    contents: hand cream
  - id: hairtie-1
    category: hair tie
    position: [-0.18, 0.2, 0.003]
    color: black
  - id: hairtie-2
    category: hair tie
    position: [-0.15, 0.35, 0.003]
    color: pinky-beige
