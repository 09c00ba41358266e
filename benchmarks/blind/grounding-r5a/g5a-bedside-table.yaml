name: g5a-bedside-table
batch: "grounding-r5a"
description: >
  The bedside table has a lamp that is switched on, an iPhone on its charger,
  a Stephen King paperback lying face down with a pair of reading glasses
  resting on top of it, a glass of water, a bottle of melatonin gummies, a tube of ChapStick, an analog
  alarm clock, a box of Kleenex, a TV remote, and a blue tin of Nivea hand
  cream.
requests:
  - text: "I've been staring at the ceiling for an hour, I just can't drop off."
    kind: need
    targets: [bottle-1]
  - text: "Chuck me the ChapStick."
    kind: brand
    targets: [chapstick-1]
  - text: "Anything with a screen within reach?"
    kind: property
    targets: [phone-1]
    why: The alarm clock is analog and the remote has no screen, so only the phone has one.
  - text: "I need something to blow my nose on."
    kind: use
    targets: [kleenex-1]
  - text: "Pass me the book I was reading last night, I left it open."
    kind: reference
    targets: [book-1]
  - text: "Not the lip balm, the other moisturiser."
    kind: negation
    targets: [tin-1]
  - text: "My glasses or my phone, I'll take whichever you can reach."
    kind: alternative
    targets: [glasses-1, phone-1]
  - text: "The Nivea, the one for hands."
    kind: combined
    targets: [tin-1]
objects:
  - id: lamp-1
    category: lamp
    state: switched on
    position: [-0.15, 0.30, 0.20]
  - id: phone-1
    category: phone
    brand: iphone
    state: charging
    position: [0.15, 0.20, 0.005]
  - id: book-1
    category: book
    kind: paperback
    author: stephen king
    state: face down
    position: [0.00, 0.12, 0.015]
  - id: glasses-1
    category: reading glasses
    rests_on: book-1
    position: [0.00, 0.12, 0.035]
  - id: glass-1
    category: glass
    contents: water
    position: [0.20, 0.05, 0.06]
  - id: bottle-1
    category: bottle
    contents: melatonin gummies
    position: [0.10, 0.35, 0.05]
  - id: chapstick-1
    category: lip balm
    brand: chapstick
    position: [0.22, 0.32, 0.01]
  - id: clock-1
    category: alarm clock
    kind: analog
    position: [-0.05, 0.38, 0.06]
  - id: kleenex-1
    category: tissue box
    brand: kleenex
    position: [-0.20, 0.10, 0.06]
  - id: remote-1
    category: remote
    kind: tv
    position: [0.05, 0.25, 0.01]
  - id: tin-1
    category: tin
    brand: nivea
    contents: hand cream
    color: blue
    position: [0.25, 0.15, 0.02]
