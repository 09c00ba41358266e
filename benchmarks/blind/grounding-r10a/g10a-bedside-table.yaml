name: g10a-bedside-table
batch: "grounding-r10a"
description: >
  On the bedside table: a glass of water, a phone charger, an iPhone, a
  paperback novel, reading glasses in their case, a bottle of Tylenol, a tube
  of Burt's Bees lip balm, a small lamp that is switched off, an alarm clock,
  and a box of Kleenex.
requests:
  - text: My nose won't stop running.
    kind: need
    targets: [box-1]
  - text: Could I have the Tylenol?
    kind: brand
    targets: [bottle-1]
  - text: Something to read till I drift off.
    kind: use
    targets: [book-1]
  - text: I can't make out the small print. Pass me those.
    kind: reference
    targets: [glasses-1]
    why: the reading glasses are in their case; handing over the case also works
  - text: I'd like some medicine.
    kind: category
    targets: [bottle-1]
  - text: Anything to drink other than the water?
    kind: negation
    targets: []
    why: the glass of water is the only drink
  - text: A painkiller that isn't ibuprofen.
    kind: combined
    targets: [bottle-1]
    why: Tylenol is acetaminophen
objects:
  - id: glass-1
    category: glass
    contents: water
    position: [-0.20, 0.20, 0.06]
  - id: charger-1
    category: charger
    position: [-0.15, 0.45, 0.01]
  - id: phone-1
    category: phone
    brand: apple
    model: iphone
    position: [-0.05, 0.40, 0.01]
  - id: book-1
    category: book
    kind: paperback novel
    position: [0.05, 0.20, 0.02]
  - id: case-1
    category: glasses case
    position: [0.10, 0.30, 0.02]
  - id: glasses-1
    category: reading glasses
    in: case-1
    position: [0.10, 0.30, 0.02]
  - id: bottle-1
    category: pill bottle
    brand: tylenol
    contents: acetaminophen
    position: [0.18, 0.45, 0.05]
  - id: balm-1
    category: lip balm
    brand: "burt's bees"
    position: [0.22, 0.18, 0.01]
  - id: lamp-1
    category: lamp
    state: "off"
    position: [-0.25, 0.55, 0.18]
  - id: clock-1
    category: alarm clock
    position: [0.25, 0.55, 0.05]
  - id: box-1
    category: tissue box
    brand: kleenex
    position: [0.30, 0.30, 0.06]
