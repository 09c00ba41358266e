name: r8a-typos-bedside
batch: "reading-r8a"
style: "typos"
description: >
  On my bedsdie table theres the lamp (the shade is a bit wonky), my phnoe face down, and a glass of
  watter. Two books, the one on top is a libary book and under it is my diary. Ear plugs in a
  little case, hand cream, and my reading glases folded up next to the lamp.
requests:
  - text: my diary
    targets: [book-1]
  - text: the library book
    targets: [book-2]
  - text: a book
    targets: [book-1, book-2]
  - text: the water
    targets: [glass-1]
  - text: my glasses
    targets: [glasses-1]
  - text: the earplugs
    targets: [case-1]
objects:
  - {id: lamp-1, category: lamp, position: [-0.15, 0.35, 0.20], shade: wonky}
  - {id: phone-1, category: phone, position: [0.10, 0.15, 0.005], state: face down}
  - {id: glass-1, category: glass, position: [0.20, 0.30, 0.06], contents: water}
  - {id: book-1, category: book, position: [0.05, 0.35, 0.015], kind: diary}
  - {id: book-2, category: book, position: [0.05, 0.35, 0.04], rests_on: book-1, kind: library}
  - {id: case-1, category: case, position: [-0.05, 0.10, 0.01], contents: ear plugs, size: little}
  - {id: hand-cream-1, category: hand cream, position: [0.22, 0.12, 0.03]}
  - {id: glasses-1, category: glasses, position: [-0.05, 0.30, 0.01], kind: reading, state: folded}
