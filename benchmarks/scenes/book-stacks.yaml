name: book-stacks
description: >
  Two stacks of books lie on the table. The left stack has a red book at the bottom, a
  blue book on it and a green book on top. The right stack has a blue book at the bottom
  and a red book on top.
requests:
  - text: give me a book
    targets: [book-a1, book-a2, book-a3, book-b1, book-b2]
  - text: give me a red book
    targets: [book-a1, book-b2]
  - text: the blue book
    targets: [book-a2, book-b1]
objects:
  - {id: book-a1, category: book, position: [-0.15, 0.4, 0.015], color: red}
  - {id: book-a2, category: book, position: [-0.15, 0.4, 0.045], rests_on: book-a1, color: blue}
  - {id: book-a3, category: book, position: [-0.15, 0.4, 0.075], rests_on: book-a2, color: green}
  - {id: book-b1, category: book, position: [0.15, 0.4, 0.015], color: blue}
  - {id: book-b2, category: book, position: [0.15, 0.4, 0.045], rests_on: book-b1, color: red}
