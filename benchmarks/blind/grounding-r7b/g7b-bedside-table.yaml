name: g7b-bedside-table
batch: "grounding-r7b"
description: >
  A bedside table with a lamp, a glass of water, an iPhone lying next to its
  charger, a paperback copy of Dune, a pair of reading glasses, a tin of
  Altoids, a bottle of melatonin, a ChapStick, an analogue alarm clock, a box of
  Kleenex and a TV remote.
requests:
  - text: "I just can't fall asleep tonight."
    kind: need
    targets: [bottle-1]
    why: "Melatonin is the sleep aid on the table."
  - text: "Pass me the ChapStick, my lips are killing me."
    kind: brand
    targets: [balm-1]
  - text: "Something with a screen."
    kind: property
    targets: [phone-1]
    why: "The alarm clock is analogue; the phone is the only thing with a screen."
  - text: "My glasses, the ones I had on a minute ago. Not the water."
    kind: reference
    targets: [glasses-1]
  - text: "Something for my breath that isn't gum."
    kind: combined
    targets: [tin-1]
  - text: "Either the book or the remote, whichever you reach first."
    kind: alternative
    targets: [book-1, remote-1]
  - text: "Is there any medicine here?"
    kind: category
    targets: [bottle-1]
    why: "The melatonin is the only medicine-like item."
  - text: "Something to blow my nose with."
    kind: use
    targets: [box-1]
objects:
  - id: lamp-1
    category: lamp
    position: [-0.20, 0.35, 0.20]
  - id: glass-1
    category: glass
    contents: water
    position: [0.10, 0.25, 0.06]
  - id: phone-1
    category: phone
    brand: apple
    model: iphone
    position: [-0.05, 0.15, 0.005]
  - id: charger-1
    category: charger
    position: [-0.10, 0.20, 0.01]
  - id: book-1
    category: book
    type: paperback
    title: dune
    position: [0.00, 0.30, 0.015]
  - id: glasses-1
    category: reading glasses
    position: [0.15, 0.12, 0.01]
  - id: tin-1
    category: tin
    brand: altoids
    contents: mints
    position: [0.22, 0.18, 0.01]
  - id: bottle-1
    category: bottle
    contents: melatonin
    position: [0.25, 0.35, 0.05]
  - id: balm-1
    category: lip balm
    brand: chapstick
    position: [0.18, 0.25, 0.01]
  - id: clock-1
    category: alarm clock
    type: analogue
    position: [-0.15, 0.45, 0.06]
  - id: box-1
    category: box
    brand: kleenex
    contents: tissues
    position: [0.10, 0.45, 0.05]
  - id: remote-1
    category: remote
    type: tv
    position: [-0.22, 0.12, 0.01]
