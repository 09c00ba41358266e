name: g14a-bedside-table
batch: "grounding-r14a"
description: >
  The bedside table has a lamp, a glass of water, an iPhone on its charger, a
  paperback novel and a pair of reading glasses. There is a bottle of Tylenol,
  a ChapStick, an alarm clock, a box of Kleenex, a tin of Altoids, a mug of
  chamomile tea that has gone cold, and a bottle of melatonin.
requests:
  - text: "I just can't fall asleep tonight."
    kind: need
    targets: [bottle-2, mug-1]
    why: melatonin and chamomile tea are both things people take to sleep
  - text: "Pass the ChapStick?"
    kind: brand
    targets: [chapstick-1]
  - text: "Do you see my Advil anywhere?"
    kind: brand
    targets: []
    why: the only painkiller is Tylenol, which is a different product
  - text: "Something minty to freshen my breath"
    kind: property
    targets: [tin-1]
  - text: "Something to read before bed"
    kind: use
    targets: [book-1]
  - text: "A drink that isn't the tea"
    kind: negation
    targets: [glass-1]
  - text: "My glasses or my phone, whichever you reach first"
    kind: alternative
    targets: [glasses-1, phone-1]
  - text: "Unplug that thing that's charging and bring it here."
    kind: reference
    targets: [phone-1]
objects:
  - id: lamp-1
    category: lamp
    position: [-0.20, 0.40, 0.20]
  - id: glass-1
    category: glass
    contents: water
    position: [0.05, 0.20, 0.06]
  - id: phone-1
    category: phone
    brand: apple
    model: iphone
    state: charging
    position: [0.15, 0.35, 0.01]
  - id: book-1
    category: book
    kind: paperback
    position: [-0.10, 0.12, 0.02]
  - id: glasses-1
    category: reading glasses
    position: [-0.05, 0.20, 0.02]
  - id: bottle-1
    category: pill bottle
    brand: tylenol
    contents: acetaminophen
    position: [0.20, 0.45, 0.05]
  - id: chapstick-1
    category: lip balm
    brand: chapstick
    position: [0.25, 0.15, 0.01]
  - id: clock-1
    category: alarm clock
    position: [-0.22, 0.20, 0.05]
  - id: tissues-1
    category: tissue box
    brand: kleenex
    position: [0.10, 0.50, 0.06]
  - id: tin-1
    category: tin
    brand: altoids
    contents: mints
    position: [0.28, 0.25, 0.01]
  - id: mug-1
    category: mug
    contents: chamomile tea
    state: cold
    position: [0.00, 0.35, 0.05]
  - id: bottle-2
    category: pill bottle
    contents: melatonin
    position: [0.25, 0.45, 0.05]
