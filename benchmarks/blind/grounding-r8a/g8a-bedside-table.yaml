name: g8a-bedside-table
batch: "grounding-r8a"
description: >
  A bedside table with a lamp, a glass of water, a phone charging on a cable, a
  pair of reading glasses, a paperback novel, a Burt's Bees lip balm, a bottle
  of melatonin gummies, a box of Kleenex, an alarm clock, and a jar of hand
  cream.
requests:
  - text: My nose won't stop running.
    kind: need
    targets: [box-1]
  - text: Pass me the Burt's Bees.
    kind: brand
    targets: [lip-balm-1]
  - text: something chewy
    kind: property
    targets: [bottle-1]
  - text: I want something to read before I drift off.
    kind: use
    targets: [book-1]
  - text: Anything to drink besides water?
    kind: negation
    targets: []
    why: the glass of water is the only drink
  - text: That thing charging on the cable, bring it over.
    kind: reference
    targets: [phone-1]
  - text: Either the book or my reading glasses.
    kind: alternative
    targets: [book-1, glasses-1]
  - text: Something for dry skin that isn't for my lips.
    kind: combined
    targets: [jar-1]
objects:
  - {id: lamp-1, category: lamp, position: [-0.20, 0.35, 0.20]}
  - {id: glass-1, category: glass, contents: water, position: [0.10, 0.15, 0.06]}
  - {id: phone-1, category: phone, state: charging, position: [0.00, 0.20, 0.01]}
  - {id: glasses-1, category: reading glasses, position: [-0.10, 0.12, 0.02]}
  - {id: book-1, category: book, kind: paperback, position: [0.05, 0.40, 0.02]}
  - {id: lip-balm-1, category: lip balm, brand: burt's bees, position: [0.18, 0.22, 0.01]}
  - {id: bottle-1, category: bottle, contents: melatonin gummies, position: [0.20, 0.35, 0.05]}
  - {id: box-1, category: tissue box, brand: kleenex, position: [-0.22, 0.12, 0.05]}
  - {id: clock-1, category: alarm clock, position: [0.22, 0.10, 0.04]}
  - {id: jar-1, category: jar, contents: hand cream, position: [0.12, 0.30, 0.03]}
