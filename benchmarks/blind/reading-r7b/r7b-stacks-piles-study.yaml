name: r7b-stacks-piles-study
batch: "reading-r7b"
style: "stacks-piles"
description: >
  Books everywhere on the study table. On the right there's a tower, from the
  bottom up: an atlas, a red dictionary, two paperbacks, and a little notebook
  perched on top. On the left a smaller pile: my laptop, a magazine lying on
  it, and my glasses on the magazine.
requests:
  - text: the atlas
    targets: [atlas-1]
  - text: one of the paperbacks
    targets: [book-1, book-2]
  - text: the thing at the very top of the tall stack
    targets: [notebook-1]
  - text: my glasses
    targets: [glasses-1]
  - text: the laptop
    targets: [laptop-1]
  - text: the red dictionary
    targets: [dictionary-1]
objects:
  - id: atlas-1
    category: atlas
    position: [0.30, 0.45, 0.02]
  - id: dictionary-1
    category: dictionary
    position: [0.30, 0.45, 0.06]
    rests_on: atlas-1
    color: red
  - id: book-1
    category: book
    position: [0.30, 0.45, 0.095]
    rests_on: dictionary-1
    kind: paperback
  - id: book-2
    category: book
    position: [0.30, 0.45, 0.12]
    rests_on: book-1
    kind: paperback
  - id: notebook-1
    category: notebook
    position: [0.30, 0.45, 0.14]
    rests_on: book-2
  - id: laptop-1
    category: laptop
    position: [-0.30, 0.40, 0.01]
  - id: magazine-1
    category: magazine
    position: [-0.30, 0.40, 0.023]
    rests_on: laptop-1
  - id: glasses-1
    category: glasses
    position: [-0.30, 0.40, 0.035]
    rests_on: magazine-1
