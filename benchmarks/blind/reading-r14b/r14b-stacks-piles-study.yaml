name: r14b-stacks-piles-study
batch: "reading-r14b"
style: "stacks-piles"
description: >-
  Two piles of books on the study desk. The left pile, from the bottom up: a
  thick red dictionary, a green atlas, and a small paperback with a torn cover.
  The right pile is only two things, a blue notebook under a grey hardback, and
  someone has put a coffee mug on top of the hardback. A pair of glasses is
  folded on the paperback.
requests:
  - text: the dictionary
    targets: [book-1]
  - text: the atlas
    targets: [book-2]
  - text: the book on top of the left pile
    targets: [book-3]
  - text: the blue notebook
    targets: [notebook-1]
  - text: a book
    targets: [book-1, book-2, book-3, book-4]
  - text: the mug
    targets: [mug-1]
  - text: the grey one
    targets: [book-4]
objects:
  - id: book-1
    category: book
    position: [-0.25, 0.40, 0.03]
    kind: dictionary
    color: red
    thickness: thick
  - id: book-2
    category: book
    position: [-0.25, 0.40, 0.075]
    rests_on: book-1
    kind: atlas
    color: green
  - id: book-3
    category: book
    position: [-0.25, 0.40, 0.10]
    rests_on: book-2
    kind: paperback
    size: small
    cover: torn
  - id: glasses-1
    category: glasses
    position: [-0.25, 0.40, 0.12]
    rests_on: book-3
    state: folded
  - id: notebook-1
    category: notebook
    position: [0.25, 0.40, 0.01]
    color: blue
  - id: book-4
    category: book
    position: [0.25, 0.40, 0.04]
    rests_on: notebook-1
    kind: hardback
    color: grey
  - id: mug-1
    category: mug
    position: [0.25, 0.40, 0.11]
    rests_on: book-4
    kind: coffee
