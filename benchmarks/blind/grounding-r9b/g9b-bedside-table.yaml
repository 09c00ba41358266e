name: g9b-bedside-table
batch: "grounding-r9b"
description: >
  A bedside table. A lamp stands at the back beside a paperback novel with a
  bookmark in it and a Kindle. There is a glass of water, a bottle of Tylenol, a
  pair of reading glasses in a case, a tube of hand cream, an iPhone on its
  charger, and a small alarm clock. A mug of chamomile tea, still warm, sits at
  the front next to a box of Kleenex.
requests:
  - text: I can't read a word without my glasses
    kind: need
    targets: [glasses-1]
  - text: something to read that isn't the Kindle
    kind: negation
    targets: [book-1]
  - text: my phone please
    kind: category
    targets: [phone-1]
  - text: something warm to help me sleep
    kind: combined
    targets: [mug-1]
  - text: pass me a tissue, I've got the sniffles
    kind: need
    targets: [box-1]
  - text: the water or the tea, whichever is closer
    kind: alternative
    targets: [glass-1, mug-1]
  - text: did the Tylenol end up over there? hand it here
    kind: brand
    targets: [bottle-1]
objects:
  - {id: lamp-1, category: lamp, position: [-0.20, 0.35, 0.20]}
  - {id: book-1, category: book, kind: paperback, position: [-0.05, 0.35, 0.02]}
  - {id: kindle-1, category: e-reader, brand: kindle, position: [0.10, 0.35, 0.01]}
  - {id: glass-1, category: glass, contents: water, position: [0.20, 0.25, 0.06]}
  - {id: bottle-1, category: pill bottle, brand: tylenol, position: [0.25, 0.40, 0.04]}
  - {id: case-1, category: glasses case, position: [-0.20, 0.15, 0.02]}
  - {id: glasses-1, category: reading glasses, in: case-1, position: [-0.20, 0.15, 0.02]}
  - {id: tube-1, category: hand cream, position: [0.00, 0.20, 0.02]}
  - {id: phone-1, category: phone, brand: iphone, position: [-0.10, 0.25, 0.01]}
  - {id: clock-1, category: alarm clock, position: [0.30, 0.10, 0.05]}
  - {id: mug-1, category: mug, contents: chamomile tea, state: warm, position: [0.05, 0.08, 0.05]}
  - {id: box-1, category: box, brand: kleenex, contents: tissues, position: [-0.30, 0.08, 0.05]}
