name: r4b-typos-bedside
batch: "reading-r4b"
style: "typos"
description: >
  bedside tabel: lamp (off), my fone charging, glases case, a glas of water, alarm
  clok and 2 books on top of eachother, the top one is a libary book so dont lose
  it. also a pakcet of paracetamol
requests:
  - text: my phone
    targets: [phone-1]
  - text: the library book
    targets: [book-2]
  - text: the book underneath
    targets: [book-1]
  - text: a book
    targets: [book-1, book-2]
  - text: some water
    targets: [glass-1]
  - text: painkillers
    targets: [packet-1]
objects:
  - {id: lamp-1, category: lamp, state: "off", position: [0.0, 0.35, 0.20]}
  - {id: phone-1, category: phone, state: charging, position: [0.15, 0.15, 0.005]}
  - {id: case-1, category: glasses case, position: [-0.15, 0.15, 0.02]}
  - {id: glass-1, category: glass, contents: water, position: [0.12, 0.30, 0.06]}
  - {id: clock-1, category: alarm clock, position: [-0.12, 0.32, 0.05]}
  - {id: book-1, category: book, position: [-0.05, 0.20, 0.015]}
  - {id: book-2, category: book, kind: library, rests_on: book-1, position: [-0.05, 0.20, 0.045]}
  - {id: packet-1, category: packet, contents: paracetamol, position: [0.20, 0.22, 0.01]}
