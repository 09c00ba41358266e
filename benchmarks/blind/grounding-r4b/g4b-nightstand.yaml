name: g4b-nightstand
batch: "grounding-r4b"
description: >
  A nightstand beside the bed. There is a lamp, a glass of water, an iPhone, a
  novel, a pair of reading glasses, a bottle of melatonin gummies, a tin of
  Nivea cream, a Chapstick, an alarm clock, a box of Kleenex, a case of
  earplugs, a TV remote, and a phone charger.
requests:
  - text: "I just can't fall asleep tonight."
    kind: need
    targets: [bottle-1, earplugs-1]
    why: "Melatonin is a sleep aid; earplugs block noise."
  - text: "Where's my Chapstick?"
    kind: brand
    targets: [lip-1]
  - text: "Something to blow my nose on."
    kind: use
    targets: [box-1]
  - text: "Anything moisturising?"
    kind: property
    targets: [tin-1, lip-1]
    why: "Nivea cream and lip balm both moisturise."
  - text: "The book I was reading last night, is it still there? Pass it over."
    kind: reference
    targets: [book-1]
  - text: "Something to drink that isn't water."
    kind: negation
    targets: []
    why: "The glass of water is the only drink."
  - text: "My glasses or the lamp, I can't see a thing."
    kind: alternative
    targets: [glasses-1, lamp-1]
  - text: "Something for dry lips, not the hand cream."
    kind: combined
    targets: [lip-1]
objects:
  - id: lamp-1
    category: lamp
    position: [-0.15, 0.30, 0.20]
  - id: glass-1
    category: glass
    contents: water
    position: [0.10, 0.20, 0.06]
  - id: phone-1
    category: phone
    brand: apple
    model: iphone
    position: [0.05, 0.08, 0.01]
  - id: book-1
    category: book
    kind: novel
    position: [-0.05, 0.12, 0.02]
  - id: glasses-1
    category: reading glasses
    position: [0.15, 0.10, 0.01]
  - id: bottle-1
    category: bottle
    contents: melatonin gummies
    position: [0.20, 0.30, 0.05]
  - id: tin-1
    category: tin
    contents: cream
    brand: nivea
    position: [0.22, 0.15, 0.02]
  - id: lip-1
    category: lip balm
    brand: chapstick
    position: [0.18, 0.05, 0.01]
  - id: clock-1
    category: alarm clock
    position: [-0.20, 0.10, 0.05]
  - id: box-1
    category: box
    contents: tissues
    brand: kleenex
    position: [0.00, 0.32, 0.06]
  - id: earplugs-1
    category: earplugs
    position: [-0.10, 0.05, 0.01]
  - id: remote-1
    category: remote
    kind: tv
    position: [0.25, 0.25, 0.01]
  - id: charger-1
    category: phone charger
    position: [-0.25, 0.28, 0.01]
