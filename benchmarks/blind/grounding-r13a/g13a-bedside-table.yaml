name: g13a-bedside-table
batch: "grounding-r13a"
description: >
  A bedside table with a reading lamp, a glass of water, a paperback novel
  with a Kindle lying on top of it, an iPhone plugged in and charging, a digital alarm clock, a bottle
  of melatonin, a tube of Carmex lip balm, a pair of reading glasses in their
  case, a box of Kleenex, a little tin of foam earplugs and a mug of
  chamomile tea that's gone cold.
requests:
  - text: "I just can't drop off tonight."
    kind: need
    targets: [bottle-1, tin-1, mug-1]
    why: "melatonin, earplugs and chamomile tea are all sleep aids"
  - text: "Pass me my Kindle?"
    kind: brand
    targets: [kindle-1]
  - text: "Anything with a screen on it."
    kind: property
    targets: [kindle-1, phone-1, clock-1]
    why: "the digital alarm clock has a display too"
  - text: "I need to blow my nose."
    kind: use
    targets: [box-1]
  - text: "Something to read — not the Kindle, I want a real book."
    kind: negation
    targets: [book-1]
  - text: "My glasses or the lamp, I can barely see the page."
    kind: alternative
    targets: [glasses-1, lamp-1]
  - text: "The thing on charge — unplug it and hand it to me."
    kind: reference
    targets: [phone-1]
  - text: "Something hot to drink would be lovely."
    kind: combined
    targets: []
    why: "the tea has gone cold and the water isn't hot"
objects:
  - id: lamp-1
    category: lamp
    position: [-0.2, 0.3, 0.2]
  - id: glass-1
    category: glass
    contents: water
    position: [0.1, 0.12, 0.06]
  - id: book-1
    category: book
    kind: paperback novel
    position: [0.0, 0.2, 0.02]
  - id: kindle-1
    category: e-reader
    brand: kindle
    position: [0.05, 0.22, 0.05]
    rests_on: book-1
  - id: phone-1
    category: phone
    brand: iphone
    state: charging
    position: [0.15, 0.25, 0.01]
  - id: clock-1
    category: alarm clock
    kind: digital
    position: [0.2, 0.2, 0.05]
  - id: bottle-1
    category: bottle
    contents: melatonin
    position: [-0.1, 0.1, 0.04]
  - id: balm-1
    category: lip balm
    brand: carmex
    position: [-0.05, 0.08, 0.01]
  - id: case-1
    category: glasses case
    position: [0.22, 0.05, 0.02]
  - id: glasses-1
    category: reading glasses
    position: [0.22, 0.05, 0.02]
    in: case-1
  - id: box-1
    category: box
    brand: kleenex
    contents: tissues
    position: [-0.15, 0.05, 0.06]
  - id: tin-1
    category: tin
    contents: earplugs
    position: [0.0, 0.05, 0.01]
  - id: mug-1
    category: mug
    contents: chamomile tea
    state: cold
    position: [0.1, 0.05, 0.05]
