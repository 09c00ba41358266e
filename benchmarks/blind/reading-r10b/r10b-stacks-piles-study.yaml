name: r10b-stacks-piles-study
batch: "reading-r10b"
style: "stacks-piles"
description: >
  Two piles of books on the study desk. The left pile, starting from the
  bottom: a fat dictionary, a grey atlas, then a paperback. The right pile is
  only one red hardback, and my coffee mug is parked on top of it. In front
  of the piles, three folders lie one on another, blue, blue and a green one
  on top. The laptop is sitting on a closed ring binder over on the far right.
requests:
  - text: the dictionary
    targets: [book-1]
  - text: a blue folder
    targets: [folder-1, folder-2]
  - text: the top folder
    targets: [folder-3]
  - text: pass me a book
    targets: [book-1, book-2, book-3, book-4]
  - text: my mug
    targets: [mug-1]
  - text: the ring binder
    targets: [binder-1]
  - text: the book the mug is on
    targets: [book-4]
objects:
  - id: book-1
    category: book
    position: [-0.3, 0.6, 0.04]
    kind: dictionary
    size: fat
  - id: book-2
    category: book
    position: [-0.3, 0.6, 0.095]
    rests_on: book-1
    kind: atlas
    color: grey
  - id: book-3
    category: book
    position: [-0.3, 0.6, 0.12]
    rests_on: book-2
    kind: paperback
  - id: book-4
    category: book
    position: [0.0, 0.6, 0.02]
    color: red
    kind: hardback
  - id: mug-1
    category: mug
    position: [0.0, 0.6, 0.09]
    rests_on: book-4
    kind: coffee mug
  - id: folder-1
    category: folder
    position: [-0.15, 0.25, 0.003]
    color: blue
  - id: folder-2
    category: folder
    position: [-0.15, 0.25, 0.009]
    rests_on: folder-1
    color: blue
  - id: folder-3
    category: folder
    position: [-0.15, 0.25, 0.015]
    rests_on: folder-2
    color: green
  - id: binder-1
    category: ring binder
    position: [0.4, 0.4, 0.025]
    state: closed
  - id: laptop-1
    category: laptop
    position: [0.4, 0.4, 0.06]
    rests_on: binder-1
