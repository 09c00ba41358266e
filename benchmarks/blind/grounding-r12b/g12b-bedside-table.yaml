name: g12b-bedside-table
batch: "grounding-r12b"
description: >
  A bedside table with a lamp at the back. In front of it are an iPhone on its
  charging cable, a Kindle, a paperback novel, a glass of water, a box of
  Kleenex, a tube of Burt's Bees lip balm, a bottle of melatonin gummies, a pair
  of reading glasses, an alarm clock and a tube of hand cream.
requests:
  - text: it's 2am and I still can't drift off
    kind: need
    targets: [bottle-1]
  - text: I've got an early flight, what can I set a wake-up alarm on?
    kind: use
    targets: [clock-1, phone-1]
  - text: pass me something to read
    kind: category
    targets: [kindle-1, book-1]
  - text: I want to read but my eyes are done with screens
    kind: negation
    targets: [book-1]
  - text: I had them on my nose before I dozed off - where'd they go? hand them over
    kind: reference
    targets: [glasses-1]
    why: the reading glasses
  - text: my skin's so dry, anything moisturizing?
    kind: property
    targets: [balm-1, cream-1]
  - text: have you seen my AirPods? bring them here
    kind: brand
    targets: []
    why: there are no AirPods on the table
  - text: the phone or the Kindle, I just want to scroll for a bit
    kind: alternative
    targets: [phone-1, kindle-1]
objects:
  - {id: lamp-1, category: lamp, position: [0.00, 0.50, 0.20]}
  - {id: phone-1, category: phone, brand: iphone, state: charging, position: [-0.20, 0.25, 0.01]}
  - {id: kindle-1, category: e-reader, brand: kindle, position: [-0.08, 0.22, 0.01]}
  - {id: book-1, category: book, type: paperback, position: [0.05, 0.20, 0.02]}
  - {id: glass-1, category: glass, contents: water, position: [0.20, 0.35, 0.06]}
  - {id: box-1, category: tissue box, brand: kleenex, position: [-0.22, 0.45, 0.06]}
  - {id: balm-1, category: lip balm, brand: burt's bees, position: [0.12, 0.10, 0.01]}
  - {id: bottle-1, category: bottle, contents: melatonin gummies, position: [0.22, 0.15, 0.05]}
  - {id: glasses-1, category: reading glasses, position: [-0.05, 0.08, 0.01]}
  - {id: clock-1, category: alarm clock, position: [0.20, 0.48, 0.05]}
  - {id: cream-1, category: hand cream, position: [0.28, 0.10, 0.02]}
