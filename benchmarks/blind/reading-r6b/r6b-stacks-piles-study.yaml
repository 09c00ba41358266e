name: r6b-stacks-piles-study
batch: "reading-r6b"
style: "stacks-piles"
description: >
  Two piles on the study desk. Left pile, bottom to top: a thick dictionary, a
  red hardback, then a paperback with a torn cover, and somebody has balanced a
  mug of cold coffee on top of the lot. The right pile is just two magazines
  with the TV remote lying on the upper one. A pencil is lying in the gap
  between the piles.
requests:
  - text: the red book
    targets: [book-2]
  - text: the dictionary
    targets: [book-1]
  - text: a book
    targets: [book-1, book-2, book-3]
  - text: the magazine at the bottom
    targets: [magazine-1]
  - text: the remote
    targets: [remote-1]
  - text: the mug on top
    targets: [mug-1]
objects:
  - id: book-1
    category: dictionary
    position: [-0.30, 0.40, 0.04]
    thickness: thick
  - id: book-2
    category: book
    position: [-0.30, 0.40, 0.10]
    rests_on: book-1
    color: red
    kind: hardback
  - id: book-3
    category: book
    position: [-0.30, 0.40, 0.13]
    rests_on: book-2
    kind: paperback
    state: torn cover
  - id: mug-1
    category: mug
    position: [-0.30, 0.40, 0.19]
    rests_on: book-3
    contents: coffee
    state: cold
  - id: magazine-1
    category: magazine
    position: [0.25, 0.40, 0.003]
  - id: magazine-2
    category: magazine
    position: [0.25, 0.40, 0.008]
    rests_on: magazine-1
  - id: remote-1
    category: remote
    position: [0.25, 0.40, 0.02]
    rests_on: magazine-2
    kind: tv
  - id: pencil-1
    category: pencil
    position: [-0.02, 0.40, 0.005]
