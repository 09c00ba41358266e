name: r11b-brands-bedside
batch: "reading-r11b"
style: "brands"
description: >
  Bedside table. The Kindle's at the front, on top of a battered paperback of Dune I keep
  meaning to reread. Box of Kleenex at the back, a tube of Nivea, my iPhone face down,
  a bottle of Evian about half gone, and the Beats headphones hanging off the edge.
requests:
  - text: my Kindle
    targets: [ereader-1]
  - text: the copy of Dune
    targets: [book-1]
  - text: something to read
    targets: [ereader-1, book-1]
  - text: a tissue
    targets: [box-1]
  - text: some water
    targets: [bottle-1]
  - text: the headphones
    targets: [headphones-1]
  - text: my phone
    targets: [phone-1]
objects:
  - {id: book-1, category: book, position: [0.0, 0.1, 0.015], title: dune, kind: paperback, state: battered}
  - {id: ereader-1, category: e-reader, position: [0.0, 0.1, 0.035], rests_on: book-1, brand: kindle}
  - {id: box-1, category: box, position: [-0.1, 0.35, 0.06], brand: kleenex}
  - {id: tube-1, category: tube, position: [0.15, 0.25, 0.02], brand: nivea}
  - {id: phone-1, category: phone, position: [-0.15, 0.2, 0.005], brand: apple, model: iphone, state: face down}
  - {id: bottle-1, category: bottle, position: [0.15, 0.38, 0.1], brand: evian, contents: water, state: half gone}
  - {id: headphones-1, category: headphones, position: [0.22, 0.15, 0.03], brand: beats}
