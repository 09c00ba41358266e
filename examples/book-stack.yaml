name: book-stack
description: >
  Three books lie in a stack on the table: a red book at the bottom, a green book
  on it and a blue book on top. A steel pot with a steel lid on it stands to their
  right, with a white egg inside the pot.
requests:
  - text: give me a book
    targets: [book-red, book-green, book-blue]
  - text: give me the egg
    targets: [egg-1]
objects:
  - {id: book-red, category: book, position: [-0.10, 0.40, 0.015], color: red}
  - {id: book-green, category: book, position: [-0.10, 0.40, 0.045], rests_on: book-red, color: green}
  - {id: book-blue, category: book, position: [-0.10, 0.40, 0.075], rests_on: book-green, color: blue}
  - {id: pot-1, category: pot, position: [0.15, 0.40, 0.06], material: steel}
  - {id: lid-1, category: lid, position: [0.15, 0.40, 0.125], rests_on: pot-1, material: steel}
  - {id: egg-1, category: egg, position: [0.15, 0.40, 0.03], in: pot-1, color: white}
