name: r14a-stacks-piles-study
batch: "reading-r14a"
style: "stacks-piles"
description: >
  Two piles on the study desk. The left pile, from the bottom up: a big
  atlas, a dictionary, then two paperbacks, green under orange, and somebody
  has left a mug balanced on top of the orange one. The right pile is just
  magazines, four of them, and the top one is this month's issue.
requests:
  - text: the atlas
    targets: [book-1]
  - text: a paperback
    targets: [book-3, book-4]
  - text: the mug
    targets: [mug-1]
  - text: this month's magazine
    targets: [magazine-4]
  - text: an old magazine, not the new one
    targets: [magazine-1, magazine-2, magazine-3]
  - text: a book
    targets: [book-1, book-2, book-3, book-4]
  - text: the green paperback
    targets: [book-3]
objects:
  - id: book-1
    category: book
    position: [-0.25, 0.40, 0.015]
    kind: atlas
    size: big
  - id: book-2
    category: book
    position: [-0.25, 0.40, 0.05]
    rests_on: book-1
    kind: dictionary
  - id: book-3
    category: book
    position: [-0.25, 0.40, 0.075]
    rests_on: book-2
    kind: paperback
    color: green
  - id: book-4
    category: book
    position: [-0.25, 0.40, 0.095]
    rests_on: book-3
    kind: paperback
    color: orange
  - id: mug-1
    category: mug
    position: [-0.25, 0.40, 0.15]
    rests_on: book-4
  - id: magazine-1
    category: magazine
    position: [0.25, 0.40, 0.002]
  - id: magazine-2
    category: magazine
    position: [0.25, 0.40, 0.006]
    rests_on: magazine-1
  - id: magazine-3
    category: magazine
    position: [0.25, 0.40, 0.010]
    rests_on: magazine-2
  - id: magazine-4
    category: magazine
    position: [0.25, 0.40, 0.014]
    rests_on: magazine-3
    issue: this month's
