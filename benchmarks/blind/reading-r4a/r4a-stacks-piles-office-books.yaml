name: r4a-stacks-piles-office-books
batch: "reading-r4a"
style: "stacks-piles"
description: >
  There are two piles of books on the desk. The left pile, from the bottom up: a
  thick red dictionary, a green paperback, and a little spiral-bound notebook on
  top. The right pile has a big atlas at the bottom, then two blue hardbacks,
  and my coffee mug sitting on top of those, still with cold coffee in it.
  Between the two piles there's a stapler and an unopened ream of printer paper.
requests:
  - text: "the dictionary"
    targets: [dictionary-1]
  - text: "a blue book"
    targets: [book-2, book-3]
  - text: "get me the atlas"
    targets: [atlas-1]
  - text: "my mug"
    targets: [mug-1]
  - text: "a book, any book"
    targets: [dictionary-1, book-1, atlas-1, book-2, book-3]
  - text: "the spiral notebook"
    targets: [notebook-1]
objects:
  - id: dictionary-1
    category: dictionary
    position: [-0.3, 0.4, 0.03]
    color: red
    thickness: thick
  - id: book-1
    category: book
    position: [-0.3, 0.4, 0.07]
    rests_on: dictionary-1
    kind: paperback
    color: green
  - id: notebook-1
    category: notebook
    position: [-0.3, 0.4, 0.09]
    rests_on: book-1
    binding: spiral
  - id: atlas-1
    category: atlas
    position: [0.3, 0.4, 0.02]
  - id: book-2
    category: book
    position: [0.3, 0.4, 0.055]
    rests_on: atlas-1
    kind: hardback
    color: blue
  - id: book-3
    category: book
    position: [0.3, 0.4, 0.09]
    rests_on: book-2
    kind: hardback
    color: blue
  - id: mug-1
    category: mug
    position: [0.3, 0.4, 0.155]
    rests_on: book-3
    contents: cold coffee
  - id: stapler-1
    category: stapler
    position: [0.0, 0.3, 0.03]
  - id: paper-1
    category: paper
    position: [0.0, 0.5, 0.03]
    kind: printer
    state: unopened
