name: r13a-brands-bedside
batch: "reading-r13a"
style: "brands"
description: >
  My iPhone is on the Anker charging pad. Bottle of Evian, tube of Nivea hand
  cream, my Kindle, and a battered paperback of The Hobbit. Packet of Nurofen,
  my Fitbit, and the vanilla Yankee Candle that I never actually light.
requests:
  - text: "The Hobbit"
    targets: [book-1]
  - text: "something to read"
    targets: [book-1, ereader-1]
  - text: "the Nurofen"
    targets: [packet-1]
  - text: "the charging pad"
    targets: [pad-1]
  - text: "some water"
    targets: [bottle-1]
  - text: "the candle"
    targets: [candle-1]
objects:
  - id: pad-1
    category: charging pad
    position: [-0.15, 0.30, 0.005]
    brand: anker
  - id: phone-1
    category: phone
    position: [-0.15, 0.30, 0.015]
    rests_on: pad-1
    brand: iphone
  - id: bottle-1
    category: bottle
    position: [0.15, 0.35, 0.12]
    brand: evian
  - id: tube-1
    category: tube
    position: [0.05, 0.15, 0.015]
    brand: nivea
    contents: hand cream
  - id: ereader-1
    category: e-reader
    position: [-0.05, 0.15, 0.006]
    brand: kindle
  - id: book-1
    category: book
    position: [0.15, 0.10, 0.015]
    kind: paperback
    title: the hobbit
    state: battered
  - id: packet-1
    category: packet
    position: [0.20, 0.22, 0.01]
    brand: nurofen
  - id: watch-1
    category: fitness tracker
    position: [-0.20, 0.12, 0.01]
    brand: fitbit
  - id: candle-1
    category: candle
    position: [0.00, 0.40, 0.05]
    brand: yankee candle
    scent: vanilla
    state: unlit
