name: g14b-bedside-table
batch: "grounding-r14b"
description: >
  A bedside table with a lamp, a glass of water, a paperback novel with a pair
  of reading glasses lying on top of it, an iPhone, a bottle of melatonin, a tube of hand cream, a box
  of Kleenex, an alarm clock, and a half-drunk mug of chamomile tea.
requests:
  - text: "I've been lying awake for hours."
    kind: need
    targets: [bottle-2, mug-1]
    why: "Melatonin is a sleep aid and chamomile tea is a common bedtime drink."
  - text: "Is there anything with caffeine? I want to stay up and finish this chapter."
    kind: property
    targets: []
    why: "Chamomile tea is caffeine-free and the glass holds water."
  - text: "Where's my iPhone? Pass it."
    kind: brand
    targets: [phone-1]
  - text: "Pass me something I can read until I get sleepy."
    kind: use
    targets: [book-1]
  - text: "I can't make out the words, hand me those, the ones I read with."
    kind: reference
    targets: [glasses-1]
  - text: "Hand me a tissue."
    kind: category
    targets: [box-1]
  - text: "I'll have the water or the tea, doesn't matter which."
    kind: alternative
    targets: [glass-1, mug-1]
  - text: "Something to drink that isn't plain water and won't keep me awake."
    kind: combined
    targets: [mug-1]
objects:
  - id: lamp-1
    category: lamp
    position: [-0.20, 0.40, 0.20]
  - id: glass-1
    category: glass
    contents: water
    position: [0.05, 0.20, 0.06]
  - id: book-1
    category: book
    kind: paperback
    position: [0.15, 0.35, 0.02]
  - id: glasses-1
    category: glasses
    kind: reading glasses
    rests_on: book-1
    position: [0.15, 0.35, 0.05]
  - id: phone-1
    category: phone
    brand: iphone
    position: [-0.10, 0.15, 0.01]
  - id: bottle-2
    category: pill bottle
    contents: melatonin
    position: [0.22, 0.15, 0.04]
  - id: hand-cream-1
    category: hand cream
    position: [0.25, 0.22, 0.02]
  - id: box-1
    category: box
    brand: kleenex
    contents: tissues
    position: [-0.25, 0.15, 0.05]
  - id: clock-1
    category: alarm clock
    position: [0.10, 0.50, 0.06]
  - id: mug-1
    category: mug
    contents: chamomile tea
    state: half-drunk
    position: [-0.02, 0.30, 0.05]
