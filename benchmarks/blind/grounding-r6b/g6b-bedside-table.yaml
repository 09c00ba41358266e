name: g6b-bedside-table
batch: "grounding-r6b"
description: >
  On the bedside table: a lamp, a glass of water, an iPhone on its charger, a
  paperback novel, a bottle of melatonin, a pair of reading glasses, a digital
  alarm clock, a tube of L'Occitane hand cream, a box of Kleenex, a ChapStick,
  the TV remote and a black silk eye mask.
requests:
  - text: "I've been lying here an hour and I just can't drop off."
    kind: need
    targets: [bottle-1, mask-1]
    why: Melatonin or the eye mask would help with sleep.
  - text: "Pass me a Kleenex?"
    kind: brand
    targets: [box-1]
  - text: "Where's the book I was reading before I dozed off? Hand it over."
    kind: reference
    targets: [book-1]
  - text: "Something to flip the channel."
    kind: use
    targets: [remote-1]
  - text: "My glasses or my phone, whichever you reach first."
    kind: alternative
    targets: [glasses-1, phone-1]
  - text: "Anything to drink besides water?"
    kind: negation
    targets: []
    why: The only drink is the glass of water.
  - text: "Some sort of balm or lotion."
    kind: category
    targets: [tube-1, chapstick-1]
  - text: "Something with a screen that isn't my phone."
    kind: combined
    targets: [clock-1]
    why: The digital alarm clock has a display; the phone is excluded.
objects:
  - id: lamp-1
    category: lamp
    position: [-0.20, 0.35, 0.20]
  - id: glass-1
    category: glass
    contents: water
    position: [-0.08, 0.15, 0.06]
  - id: phone-1
    category: phone
    brand: apple
    product: iphone
    state: charging
    position: [0.05, 0.12, 0.01]
  - id: book-1
    category: book
    kind: paperback
    position: [0.15, 0.20, 0.02]
  - id: bottle-1
    category: bottle
    contents: melatonin
    position: [-0.15, 0.10, 0.05]
  - id: glasses-1
    category: reading glasses
    position: [0.18, 0.22, 0.04]
  - id: clock-1
    category: alarm clock
    kind: digital
    position: [0.10, 0.38, 0.05]
  - id: tube-1
    category: tube
    brand: "l'occitane"
    contents: hand cream
    position: [0.22, 0.08, 0.02]
  - id: box-1
    category: box
    brand: kleenex
    contents: tissues
    position: [0.25, 0.35, 0.06]
  - id: chapstick-1
    category: lip balm
    brand: chapstick
    position: [0.00, 0.05, 0.01]
  - id: remote-1
    category: remote
    position: [-0.05, 0.28, 0.01]
  - id: mask-1
    category: eye mask
    color: black
    material: silk
    position: [0.28, 0.15, 0.01]
