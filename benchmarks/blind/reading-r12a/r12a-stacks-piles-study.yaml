name: r12a-stacks-piles-study
batch: "reading-r12a"
style: "stacks-piles"
description: >
  Two piles of books on the study desk. Left pile, bottom to top: a fat red
  dictionary, a green atlas, and a thin blue notebook on the very top. The
  right pile is three paperbacks; the middle one has a torn cover, and my mug
  is balanced on top of the pile. Further back there's a cardboard box with a
  smaller box sitting on it, and a roll of tape on the small box.
requests:
  - text: I need the dictionary
    targets: [book-1]
  - text: the paperback with the torn cover
    targets: [book-4]
  - text: my mug
    targets: [mug-1]
  - text: get me a book
    targets: [book-1, book-2, book-3, book-4, book-5]
  - text: the tape
    targets: [tape-1]
  - text: the big box
    targets: [box-1]
objects:
  - id: book-1
    category: book
    position: [-0.3, 0.3, 0.03]
    color: red
    kind: dictionary
  - id: book-2
    category: book
    position: [-0.3, 0.3, 0.075]
    rests_on: book-1
    color: green
    kind: atlas
  - id: notebook-1
    category: notebook
    position: [-0.3, 0.3, 0.095]
    rests_on: book-2
    color: blue
  - id: book-3
    category: book
    position: [0.1, 0.3, 0.012]
    kind: paperback
  - id: book-4
    category: book
    position: [0.1, 0.3, 0.036]
    rests_on: book-3
    kind: paperback
    state: torn cover
  - id: book-5
    category: book
    position: [0.1, 0.3, 0.06]
    rests_on: book-4
    kind: paperback
  - id: mug-1
    category: mug
    position: [0.1, 0.3, 0.12]
    rests_on: book-5
  - id: box-1
    category: box
    position: [0.0, 0.65, 0.1]
    material: cardboard
    size: 2
  - id: box-2
    category: box
    position: [0.0, 0.65, 0.25]
    rests_on: box-1
    size: 1
  - id: tape-1
    category: tape
    position: [0.0, 0.65, 0.32]
    rests_on: box-2
