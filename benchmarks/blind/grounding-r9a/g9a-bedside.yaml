name: g9a-bedside
batch: "grounding-r9a"
description: >
  A bedside table with a glass of water, a box of Kleenex, a paperback novel,
  a pair of reading glasses, an iPhone on its charger, a tube of hand cream, a
  lip balm, a small bottle of melatonin, a TV remote, and a mug of cold
  chamomile tea.
requests:
  - text: I can't sleep
    kind: need
    targets: [melatonin-1, mug-1, book-1]
    why: melatonin or chamomile help sleep, and reading is a common remedy
  - text: my lips are so dry
    kind: need
    targets: [balm-1]
  - text: my phone keeps buzzing, can you pass it over
    kind: reference
    targets: [phone-1]
  - text: a tissue or the hand cream
    kind: alternative
    targets: [tissues-1, cream-1]
  - text: something for my chapped hands, not the lip stuff
    kind: combined
    targets: [cream-1]
  - text: a drink, not the tea though
    kind: negation
    targets: [glass-1]
  - text: something to change the channel
    kind: use
    targets: [remote-1]
  - text: a hot drink
    kind: property
    targets: []
    why: the tea is the only drink usually served hot and it has gone cold
objects:
  - {id: glass-1, category: glass, contents: water, position: [-0.20, 0.30, 0.06]}
  - {id: tissues-1, category: tissue box, brand: kleenex, position: [-0.10, 0.35, 0.06]}
  - {id: book-1, category: book, kind: paperback, position: [0.00, 0.15, 0.02]}
  - {id: glasses-1, category: reading glasses, rests_on: book-1, position: [0.00, 0.15, 0.04]}
  - {id: phone-1, category: phone, brand: iphone, position: [0.12, 0.25, 0.01]}
  - {id: cream-1, category: hand cream, position: [0.20, 0.20, 0.03]}
  - {id: balm-1, category: lip balm, position: [0.25, 0.12, 0.02]}
  - {id: melatonin-1, category: pill bottle, contents: melatonin, size: 1, position: [0.30, 0.30, 0.04]}
  - {id: remote-1, category: remote, position: [-0.25, 0.10, 0.01]}
  - {id: mug-1, category: mug, contents: chamomile tea, state: cold, position: [0.35, 0.20, 0.05]}
