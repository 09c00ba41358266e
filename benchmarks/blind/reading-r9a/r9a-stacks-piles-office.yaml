name: r9a-stacks-piles-office
batch: "reading-r9a"
style: "stacks-piles"
description: >
  Two piles of books on the desk. Left pile, bottom to top: a grey dictionary, a green atlas, a
  notebook. Right pile is just two: a big hardback with a black cover and a smaller red one sitting on
  it, and on top of the red one somebody put a mug. Between the piles, a box of tissues.
requests:
  - text: the dictionary
    targets: [book-1]
  - text: the red book
    targets: [book-5]
  - text: the mug
    targets: [mug-1]
  - text: the top of the left pile
    targets: [notebook-1]
  - text: the black book
    targets: [book-4]
  - text: the tissues
    targets: [box-1]
objects:
  - id: book-1
    category: dictionary
    position: [-0.30, 0.35, 0.03]
    color: grey
  - id: book-2
    category: atlas
    position: [-0.30, 0.35, 0.08]
    rests_on: book-1
    color: green
  - id: notebook-1
    category: notebook
    position: [-0.30, 0.35, 0.11]
    rests_on: book-2
  - id: book-4
    category: book
    position: [0.30, 0.35, 0.025]
    kind: hardback
    color: black
    size: 2
  - id: book-5
    category: book
    position: [0.30, 0.35, 0.06]
    rests_on: book-4
    color: red
    size: 1
  - id: mug-1
    category: mug
    position: [0.30, 0.35, 0.12]
    rests_on: book-5
  - id: box-1
    category: box
    position: [0.0, 0.35, 0.05]
    contents: tissues
