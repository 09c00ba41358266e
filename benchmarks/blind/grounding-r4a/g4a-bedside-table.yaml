name: g4a-bedside-table
batch: "grounding-r4a"
description: >
  A bedside table with a glass of water, a lamp, an iPhone, a pair of reading
  glasses, a paperback novel, a tube of hand cream, a box of Kleenex, a bottle
  of melatonin, an alarm clock and a cup of chamomile tea that has gone cold.
requests:
  - text: I just can't get to sleep tonight
    kind: need
    targets: [bottle-1, cup-1, book-1]
    why: melatonin, chamomile tea or a bit of reading are all common ways to get drowsy
  - text: I have to jot this dream down before I lose it
    kind: need
    targets: []
    why: there is no pen, pencil or paper on the table
  - text: can you hand me my iPhone
    kind: brand
    targets: [phone-1]
  - text: something to drink, just not that cold tea
    kind: negation
    targets: [glass-1]
  - text: I fancy reading for a bit before I turn in
    kind: use
    targets: [book-1]
  - text: it's set to go off at six and I don't need it tomorrow, pass it so I can switch it off
    kind: reference
    targets: [clock-1, phone-1]
    why: the alarm clock is the obvious one, but a phone alarm could be meant too
  - text: my glasses or the lamp, I can't see a thing
    kind: alternative
    targets: [glasses-1, lamp-1]
  - text: anything moisturising? my knuckles are cracking
    kind: property
    targets: [tube-1]
objects:
  - id: glass-1
    category: glass
    contents: water
    position: [-0.18, 0.12, 0.07]
  - id: lamp-1
    category: lamp
    position: [0.00, 0.35, 0.20]
  - id: phone-1
    category: phone
    brand: iphone
    position: [0.15, 0.10, 0.01]
  - id: glasses-1
    category: reading glasses
    position: [0.08, 0.20, 0.01]
  - id: book-1
    category: book
    kind: paperback novel
    position: [-0.10, 0.25, 0.02]
  - id: tube-1
    category: tube
    contents: hand cream
    position: [0.20, 0.25, 0.02]
  - id: box-1
    category: box
    brand: kleenex
    contents: tissues
    position: [-0.20, 0.35, 0.06]
  - id: bottle-1
    category: bottle
    contents: melatonin
    position: [0.22, 0.35, 0.05]
  - id: clock-1
    category: alarm clock
    position: [-0.05, 0.40, 0.06]
  - id: cup-1
    category: cup
    contents: chamomile tea
    state: cold
    position: [-0.22, 0.05, 0.04]
