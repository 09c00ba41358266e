name: g6a-bedside-table
batch: "grounding-r6a"
description: >
  A bedside table with a lamp, a glass of water, an iPhone, a phone charger,
  a paperback novel, a pair of reading glasses, a bottle of Natrol melatonin,
  a tin of Nivea creme, an alarm clock, a little case of foam earplugs, a box
  of Kleenex and a mug of chamomile tea that's gone cold.
requests:
  - text: My partner's snoring is keeping me up again.
    kind: need
    targets: [case-1]
  - text: I have to get my contacts out before I fall asleep.
    kind: need
    targets: []
    why: There is no lens case or contact solution here.
  - text: Where did I put my Nivea?
    kind: brand
    targets: [tin-1]
  - text: Something to drink other than that cold tea.
    kind: negation
    targets: [glass-1]
  - text: Something to help me read this tiny print.
    kind: use
    targets: [glasses-1, lamp-1]
    why: Reading glasses are the obvious help; more light from the lamp would also do.
  - text: Pass me that tea, I'll drink it anyway.
    kind: reference
    targets: [mug-1]
  - text: The glasses or the book.
    kind: alternative
    targets: [glasses-1, book-1]
  - text: Is there something here that can make a noise?
    kind: property
    targets: [clock-1, phone-1]
    why: The alarm clock and the phone can both ring.
objects:
  - id: lamp-1
    category: lamp
    position: [-0.2, 0.3, 0.2]
  - id: glass-1
    category: glass
    contents: water
    position: [0.15, 0.15, 0.06]
  - id: phone-1
    category: phone
    brand: apple
    model: iphone
    position: [0.0, 0.15, 0.005]
  - id: charger-1
    category: charger
    position: [-0.05, 0.25, 0.01]
  - id: book-1
    category: book
    kind: paperback
    position: [0.1, 0.3, 0.015]
  - id: glasses-1
    category: reading glasses
    position: [0.3, 0.3, 0.02]
  - id: bottle-1
    category: bottle
    brand: natrol
    contents: melatonin
    position: [0.2, 0.35, 0.05]
  - id: tin-1
    category: tin
    brand: nivea
    contents: creme
    position: [0.25, 0.2, 0.02]
  - id: clock-1
    category: alarm clock
    position: [-0.15, 0.12, 0.05]
  - id: case-1
    category: case
    contents: foam earplugs
    position: [0.05, 0.4, 0.01]
  - id: box-1
    category: box
    brand: kleenex
    contents: tissues
    position: [-0.25, 0.1, 0.06]
  - id: mug-1
    category: mug
    contents: chamomile tea
    state: cold
    position: [0.22, 0.08, 0.05]
