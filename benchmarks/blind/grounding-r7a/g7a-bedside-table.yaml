name: g7a-bedside-table
batch: "grounding-r7a"
description: >
  A bedside table. There is a lamp, a glass of water, an iPhone, a phone
  charger, a paperback novel, a hard glasses case with reading glasses inside,
  a bottle of melatonin, a tube of hand cream, a box of Puffs tissues, an alarm
  clock, a pair of foam earplugs, a half-drunk mug of chamomile tea that has
  gone cold, and the TV remote.
requests:
  - kind: need
    text: I just can't get to sleep tonight
    targets: [bottle-1, earplugs-1, mug-1]
    why: Melatonin, earplugs and chamomile tea are all things people use to fall asleep.
  - kind: brand
    text: pass me the Puffs, I'm going to sneeze
    targets: [box-1]
  - kind: property
    text: anything warm to drink?
    targets: []
    why: The tea has gone cold and the water is not warm.
  - kind: reference
    text: my glasses, they're in that case
    targets: [glasses-1]
  - kind: negation
    text: something to drink other than the tea
    targets: [glass-1]
  - kind: use
    text: what can I turn the TV down with?
    targets: [remote-1]
  - kind: alternative
    text: my phone or the clock, I just want to know the time
    targets: [phone-1, clock-1]
  - kind: category
    text: is there something to drink?
    targets: [glass-1, mug-1]
objects:
  - id: lamp-1
    category: lamp
    position: [-0.20, 0.30, 0.20]
  - id: glass-1
    category: glass
    contents: water
    position: [0.10, 0.15, 0.06]
  - id: phone-1
    category: phone
    brand: iphone
    position: [0.00, 0.10, 0.01]
  - id: charger-1
    category: phone charger
    position: [-0.05, 0.25, 0.01]
  - id: book-1
    category: book
    kind: paperback novel
    position: [0.15, 0.35, 0.02]
  - id: case-1
    category: glasses case
    position: [0.20, 0.05, 0.02]
  - id: glasses-1
    category: reading glasses
    position: [0.20, 0.05, 0.02]
    in: case-1
  - id: bottle-1
    category: pill bottle
    contents: melatonin
    position: [-0.10, 0.40, 0.04]
  - id: tube-1
    category: hand cream
    position: [0.05, 0.40, 0.02]
  - id: box-1
    category: tissue box
    brand: puffs
    position: [-0.25, 0.05, 0.06]
  - id: clock-1
    category: alarm clock
    position: [0.25, 0.30, 0.05]
  - id: earplugs-1
    category: earplugs
    material: foam
    position: [-0.15, 0.12, 0.01]
  - id: mug-1
    category: mug
    contents: chamomile tea
    state: cold
    position: [0.28, 0.15, 0.05]
  - id: remote-1
    category: remote
    kind: tv
    position: [-0.05, 0.05, 0.01]
