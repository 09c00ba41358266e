name: g11b-bedside-table
batch: "grounding-r11b"
description: >
  A bedside table with a glass of water, an iPhone, a phone charging cable, a
  paperback novel, a glasses case with reading glasses inside, a bottle of
  melatonin, a ChapStick, a box of Kleenex, an alarm clock, a black sleep mask,
  and a pair of orange foam earplugs.
requests:
  - text: "My lips are cracking, it's so dry in here."
    kind: need
    targets: [balm-1]
  - text: "Could you pass me something to drink?"
    kind: category
    targets: [glass-1]
  - text: "I can't sleep, he's snoring like a chainsaw."
    kind: need
    targets: [earplugs-1, bottle-1]
    why: "Earplugs block the snoring; melatonin would also help with sleeping."
  - text: "The glasses I put away earlier, could you get them for me?"
    kind: reference
    targets: [glasses-1]
  - text: "Could you hand me a Kleenex?"
    kind: brand
    targets: [box-1]
  - text: "The streetlight is shining right through the curtains, anything to block it out?"
    kind: use
    targets: [mask-1]
  - text: "My phone or the book, I just want something to do until I get sleepy."
    kind: alternative
    targets: [phone-1, book-1]
  - text: "Anything to sip on besides the water?"
    kind: negation
    targets: []
    why: "The glass of water is the only drink."
objects:
  - id: glass-1
    category: glass
    contents: water
    position: [-0.20, 0.30, 0.06]
  - id: phone-1
    category: phone
    brand: "iphone"
    position: [0.00, 0.15, 0.01]
  - id: cable-1
    category: charging cable
    position: [0.05, 0.30, 0.01]
  - id: book-1
    category: book
    kind: paperback
    position: [0.20, 0.15, 0.02]
  - id: case-1
    category: glasses case
    position: [0.20, 0.35, 0.02]
  - id: glasses-1
    category: reading glasses
    position: [0.20, 0.35, 0.02]
    in: case-1
  - id: bottle-1
    category: bottle
    contents: melatonin
    position: [-0.10, 0.40, 0.05]
  - id: balm-1
    category: lip balm
    brand: "chapstick"
    position: [-0.05, 0.12, 0.01]
  - id: box-1
    category: box
    brand: "kleenex"
    contents: tissues
    position: [-0.30, 0.15, 0.06]
  - id: clock-1
    category: alarm clock
    position: [0.00, 0.45, 0.06]
  - id: mask-1
    category: sleep mask
    color: black
    position: [0.30, 0.25, 0.01]
  - id: earplugs-1
    category: earplugs
    color: orange
    material: foam
    position: [0.12, 0.08, 0.01]
