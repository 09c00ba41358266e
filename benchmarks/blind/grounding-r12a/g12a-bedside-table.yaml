name: g12a-bedside-table
batch: "grounding-r12a"
description: >
  A bedside table: a lamp that is on, a half-full glass of water, an iPhone, a
  charging cable, a paperback novel, a pair of reading glasses, a bottle of
  melatonin, a bottle of Advil, a ChapStick, a pair of foam earplugs, an alarm
  clock and a box of tissues.
requests:
  - text: "I just can't get to sleep tonight"
    kind: need
    targets: [melatonin-1, earplugs-1]
    why: Melatonin is a sleep aid and earplugs block noise.
  - text: "toss me my ChapStick?"
    kind: brand
    targets: [chapstick-1]
  - text: "pills, but not the Advil"
    kind: negation
    targets: [melatonin-1]
  - text: "where's that book I was reading last night?"
    kind: reference
    targets: [book-1]
  - text: "something to blow my nose on"
    kind: use
    targets: [tissues-1]
  - text: "the lamp or my phone, I need a bit of light to find my slippers"
    kind: alternative
    targets: [lamp-1, phone-1]
  - text: "something for this toothache, not the stuff that makes me drowsy"
    kind: combined
    targets: [advil-1]
    why: Advil is the painkiller; melatonin is the sleep aid.
  - text: "is my watch on there?"
    kind: category
    targets: []
    why: There is an alarm clock but no watch.
objects:
  - id: lamp-1
    category: lamp
    state: "on"
    position: [-0.15, 0.30, 0.20]
  - id: glass-1
    category: glass
    contents: water
    state: half full
    position: [0.10, 0.15, 0.06]
  - id: phone-1
    category: phone
    brand: iphone
    position: [0.05, 0.05, 0.005]
  - id: cable-1
    category: charging cable
    position: [0.15, 0.05, 0.005]
  - id: book-1
    category: book
    kind: paperback
    position: [-0.05, 0.10, 0.015]
  - id: glasses-1
    category: reading glasses
    rests_on: book-1
    position: [-0.05, 0.10, 0.04]
  - id: melatonin-1
    category: bottle
    contents: melatonin
    position: [0.20, 0.25, 0.05]
  - id: advil-1
    category: bottle
    brand: advil
    contents: ibuprofen
    position: [0.25, 0.28, 0.05]
  - id: chapstick-1
    category: lip balm
    brand: chapstick
    position: [0.22, 0.10, 0.01]
  - id: earplugs-1
    category: earplugs
    material: foam
    position: [0.12, 0.30, 0.01]
  - id: clock-1
    category: alarm clock
    position: [-0.20, 0.10, 0.05]
  - id: tissues-1
    category: tissue box
    position: [0.28, 0.05, 0.06]
