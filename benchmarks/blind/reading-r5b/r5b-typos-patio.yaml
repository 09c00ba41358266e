name: r5b-typos-patio
batch: "reading-r5b"
style: "typos"
description: >
  patio tabel outside, from last night: 2 wine glases, one still with some rose
  in it, a citronella candel in a tin, the ashtry (emtpy, dont worry), a bowl of
  olivs, the bbq tongs and a pair of sunglases. oh and my book lying face down
  so i dont loose the page
requests:
  - text: the glass with the rosé in it
    targets: [glass-1]
  - text: a wine glass
    targets: [glass-1, glass-2]
  - text: the olives
    targets: [bowl-1]
  - text: my sunglasses
    targets: [sunglasses-1]
  - text: the tongs
    targets: [tongs-1]
  - text: a lighter
    targets: []
  - text: my book
    targets: [book-1]
objects:
  - {id: glass-1, category: wine glass, position: [-0.20, 0.40, 0.09], contents: rose}
  - {id: glass-2, category: wine glass, position: [-0.10, 0.42, 0.09]}
  - {id: candle-1, category: candle, position: [0.00, 0.55, 0.04], kind: citronella, holder: tin}
  - {id: ashtray-1, category: ashtray, position: [0.25, 0.50, 0.02], state: empty}
  - {id: bowl-1, category: bowl, position: [0.05, 0.30, 0.04], contents: olives}
  - {id: tongs-1, category: tongs, position: [0.35, 0.20, 0.01], kind: bbq}
  - {id: sunglasses-1, category: sunglasses, position: [-0.35, 0.15, 0.02]}
  - {id: book-1, category: book, position: [0.15, 0.12, 0.015], state: face down}
