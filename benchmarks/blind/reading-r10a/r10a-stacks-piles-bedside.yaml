name: r10a-stacks-piles-bedside
batch: "reading-r10a"
style: "stacks-piles"
description: >
  Bedside table: a pile of books, from the bottom up a fat hardback atlas, a paperback crime
  novel and a thin book of poems, with my reading glasses on top of the lot. Lamp behind
  them. A glass of water on a cork coaster at the front, and my phone lying face down on a
  small notebook next to it.
requests:
  - text: the poetry book
    targets: [book-3]
  - text: my reading glasses
    targets: [glasses-1]
  - text: the book at the bottom of the pile
    targets: [book-1]
  - text: any of the books
    targets: [book-1, book-2, book-3]
  - text: the notebook
    targets: [notebook-1]
  - text: glass of water please
    targets: [glass-1]
  - text: the crime novel
    targets: [book-2]
objects:
  - id: book-1
    category: book
    position: [-0.1, 0.35, 0.02]
    kind: atlas
    cover: hardback
  - id: book-2
    category: book
    position: [-0.1, 0.35, 0.05]
    rests_on: book-1
    cover: paperback
    kind: crime novel
  - id: book-3
    category: book
    position: [-0.1, 0.35, 0.065]
    rests_on: book-2
    kind: poetry
  - id: glasses-1
    category: reading glasses
    position: [-0.1, 0.35, 0.08]
    rests_on: book-3
  - id: lamp-1
    category: lamp
    position: [-0.05, 0.6, 0.2]
  - id: coaster-1
    category: coaster
    position: [0.1, 0.12, 0.003]
    material: cork
  - id: glass-1
    category: glass
    position: [0.1, 0.12, 0.06]
    rests_on: coaster-1
    contents: water
  - id: notebook-1
    category: notebook
    position: [0.25, 0.15, 0.005]
  - id: phone-1
    category: phone
    position: [0.25, 0.15, 0.015]
    rests_on: notebook-1
    state: face down
