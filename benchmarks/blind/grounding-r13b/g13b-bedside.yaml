name: g13b-bedside
batch: "grounding-r13b"
description: >
  A nightstand holds a glass of water, a lamp, an iPhone, a paperback novel,
  a glasses case with reading glasses inside, a bottle of Natrol melatonin, a
  tube of Aveeno hand lotion, a box of Kleenex tissues, a TV remote, an analog
  alarm clock, and a sleep mask.
requests:
  - text: "I just can't fall asleep tonight."
    kind: need
    targets: [bottle-1, mask-1]
    why: "Melatonin and a sleep mask are both sleep aids."
  - text: "Could you pass me a Kleenex?"
    kind: brand
    targets: [box-1]
  - text: "Anything with a screen?"
    kind: property
    targets: [phone-1]
    why: "The alarm clock is analog."
  - text: "I left my glasses in that case, grab them for me?"
    kind: reference
    targets: [glasses-1]
  - text: "Something to charge my phone with."
    kind: use
    targets: []
    why: "There is no charger or cable on the nightstand."
  - text: "Something to read that isn't my phone."
    kind: negation
    targets: [book-1]
  - text: "Lotion or hand cream, whatever you can find."
    kind: alternative
    targets: [lotion-1]
  - text: "Something to help me sleep that I don't have to swallow."
    kind: combined
    targets: [mask-1]
objects:
  - id: glass-1
    category: glass
    contents: water
    position: [-0.20, 0.10, 0.06]
  - id: lamp-1
    category: lamp
    position: [-0.15, 0.35, 0.20]
  - id: phone-1
    category: phone
    brand: apple
    model: iphone
    position: [0.00, 0.10, 0.01]
  - id: book-1
    category: book
    kind: paperback novel
    position: [0.12, 0.20, 0.02]
  - id: case-1
    category: glasses case
    position: [0.20, 0.08, 0.02]
  - id: glasses-1
    category: glasses
    kind: reading glasses
    position: [0.20, 0.08, 0.02]
    in: case-1
  - id: bottle-1
    category: pill bottle
    brand: natrol
    contents: melatonin
    position: [0.05, 0.30, 0.05]
  - id: lotion-1
    category: hand lotion
    brand: aveeno
    position: [0.15, 0.32, 0.02]
  - id: box-1
    category: box
    brand: kleenex
    contents: tissues
    position: [-0.05, 0.35, 0.06]
  - id: remote-1
    category: remote
    kind: tv remote
    position: [0.25, 0.25, 0.01]
  - id: clock-1
    category: alarm clock
    kind: analog
    position: [0.05, 0.42, 0.06]
  - id: mask-1
    category: sleep mask
    position: [-0.10, 0.05, 0.01]
