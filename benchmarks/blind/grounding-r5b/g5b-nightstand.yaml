name: g5b-nightstand
batch: "grounding-r5b"
description: >
  On the nightstand: a lamp, an iPhone lying on a charging pad, a glass of
  water, a paperback novel, a glasses case with reading glasses in it, a
  bottle of melatonin, a tube of hand cream, a box of Kleenex, a TV remote, a
  Kindle, and a pack of Halls cough drops.
requests:
  - text: "Where are my glasses?"
    kind: category
    targets: [glasses-1]
  - text: "Pass me the Kindle, would you?"
    kind: brand
    targets: [kindle-1]
  - text: "I've been lying here two hours and I still can't drift off."
    kind: need
    targets: [bottle-1]
    why: "Melatonin is the sleep aid."
  - text: "Something for my throat that isn't the water."
    kind: combined
    targets: [pack-1]
  - text: "Anything with a screen?"
    kind: property
    targets: [phone-1, kindle-1]
  - text: "Something to read, not the e-reader."
    kind: negation
    targets: [book-1]
  - text: "It's buzzing again, hand it here."
    kind: reference
    targets: [phone-1]
    why: "The phone is the thing that buzzes."
  - text: "I need something to blow my nose on."
    kind: use
    targets: [box-1]
objects:
  - id: lamp-1
    category: lamp
    position: [-0.15, 0.30, 0.20]
  - id: pad-1
    category: charging pad
    position: [0.10, 0.15, 0.005]
  - id: phone-1
    category: phone
    brand: iphone
    position: [0.10, 0.15, 0.015]
    rests_on: pad-1
  - id: glass-1
    category: glass
    contents: water
    position: [0.15, 0.30, 0.06]
  - id: book-1
    category: book
    kind: paperback
    position: [-0.05, 0.10, 0.015]
  - id: case-1
    category: glasses case
    position: [-0.20, 0.10, 0.015]
  - id: glasses-1
    category: reading glasses
    position: [-0.20, 0.10, 0.02]
    in: case-1
  - id: bottle-1
    category: bottle
    contents: melatonin
    position: [0.05, 0.28, 0.04]
  - id: tube-1
    category: tube
    contents: hand cream
    position: [0.20, 0.10, 0.015]
  - id: box-1
    category: box
    contents: tissues
    brand: kleenex
    position: [-0.05, 0.32, 0.06]
  - id: remote-1
    category: remote
    position: [0.20, 0.20, 0.01]
  - id: kindle-1
    category: e-reader
    brand: kindle
    position: [0.00, 0.20, 0.005]
  - id: pack-1
    category: pack
    contents: cough drops
    brand: halls
    position: [-0.20, 0.25, 0.01]
