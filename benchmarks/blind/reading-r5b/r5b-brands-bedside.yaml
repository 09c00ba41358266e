name: r5b-brands-bedside
batch: "reading-r5b"
style: "brands"
description: >
  My nightstand is a bit crowded. There's my Kindle, a battered paperback of
  Stephen King's It that I keep meaning to finish, and my iPhone sitting on its
  charging pad. Then a bottle of Evian, a tube of Carmex, a bottle of Advil, and
  the vanilla Yankee Candle my sister got me, which I never light.
requests:
  - text: my Kindle
    targets: [ereader-1]
  - text: the Stephen King book
    targets: [book-1]
  - text: the water
    targets: [bottle-1]
  - text: lip balm
    targets: [tube-1]
  - text: something for my headache
    targets: [bottle-2]
  - text: a bottle
    targets: [bottle-1, bottle-2]
  - text: my phone
    targets: [phone-1]
objects:
  - {id: ereader-1, category: e-reader, position: [-0.15, 0.12, 0.01], brand: kindle}
  - {id: book-1, category: book, position: [-0.15, 0.30, 0.02], kind: paperback, title: it, author: stephen king, state: battered}
  - {id: charger-1, category: charging pad, position: [0.15, 0.12, 0.005]}
  - {id: phone-1, category: phone, position: [0.15, 0.12, 0.015], rests_on: charger-1, brand: iphone}
  - {id: bottle-1, category: bottle, position: [0.20, 0.35, 0.11], brand: evian}
  - {id: tube-1, category: tube, position: [0.05, 0.20, 0.01], brand: carmex}
  - {id: bottle-2, category: bottle, position: [0.28, 0.30, 0.05], brand: advil}
  - {id: candle-1, category: candle, position: [-0.05, 0.40, 0.05], brand: yankee candle, scent: vanilla}
