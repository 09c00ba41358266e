name: r7a-typos-bedside
batch: "reading-r7a"
style: "typos"
description: >
  bedside tabel - lamp, my phone (chargng), glass of watter, 2 books stacked, the top one is a libary book thats due back firday.
  my ring and my wacth are in a litle dish and theres a hand cream as well
requests:
  - text: my phone
    targets: [phone-1]
  - text: the library book
    targets: [book-2]
  - text: a book
    targets: [book-1, book-2]
  - text: can you get my watch
    targets: [watch-1]
  - text: the water
    targets: [glass-1]
  - text: the book on the bottom
    targets: [book-1]
objects:
  - id: lamp-1
    category: lamp
    position: [-0.15, 0.30, 0.20]
  - id: phone-1
    category: phone
    state: charging
    position: [0.10, 0.10, 0.005]
  - id: glass-1
    category: glass
    contents: water
    position: [0.18, 0.30, 0.06]
  - id: book-1
    category: book
    position: [-0.10, 0.10, 0.015]
  - id: book-2
    category: book
    kind: library
    due: friday
    position: [-0.10, 0.10, 0.045]
    rests_on: book-1
  - id: dish-1
    category: dish
    position: [0.00, 0.25, 0.01]
  - id: ring-1
    category: ring
    position: [-0.01, 0.25, 0.01]
    in: dish-1
  - id: watch-1
    category: watch
    position: [0.02, 0.25, 0.01]
    in: dish-1
  - id: cream-1
    category: hand cream
    position: [0.20, 0.12, 0.02]
