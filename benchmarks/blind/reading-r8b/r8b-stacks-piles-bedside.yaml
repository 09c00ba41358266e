name: r8b-stacks-piles-bedside
batch: "reading-r8b"
style: "stacks-piles"
description: >
  There are two piles of books on my bedside table. The left pile, from the
  bottom up, is a fat dictionary, then a green hardback, then a paperback
  with a cracked spine, and my reading glasses are sitting on top of that.
  The right pile is only two high: a cookbook underneath and a small blue
  notebook on top of it. The lamp is behind both piles.
requests:
  - text: the dictionary
    targets: [book-1]
  - text: the top book on the left pile
    targets: [book-3]
  - text: can you get me a book
    targets: [book-1, book-2, book-3, book-4]
  - text: my reading glasses
    targets: [glasses-1]
  - text: the green one
    targets: [book-2]
  - text: the cookbook
    targets: [book-4]
objects:
  - id: book-1
    category: book
    kind: dictionary
    thickness: fat
    position: [-0.12, 0.2, 0.03]
  - id: book-2
    category: book
    kind: hardback
    color: green
    rests_on: book-1
    position: [-0.12, 0.2, 0.075]
  - id: book-3
    category: book
    kind: paperback
    state: cracked spine
    rests_on: book-2
    position: [-0.12, 0.2, 0.1]
  - id: glasses-1
    category: reading glasses
    rests_on: book-3
    position: [-0.12, 0.2, 0.12]
  - id: book-4
    category: book
    kind: cookbook
    position: [0.12, 0.2, 0.015]
  - id: notebook-1
    category: notebook
    color: blue
    size: small
    rests_on: book-4
    position: [0.12, 0.2, 0.035]
  - id: lamp-1
    category: lamp
    position: [0.0, 0.4, 0.2]
