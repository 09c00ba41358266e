name: "r3a-stacks-piles-books"
style: "stacks-piles"
batch: "reading-r3a"
description: >
  Corner of the desk, right-hand side: a pile of books with a big dictionary at
  the bottom, two paperbacks on top of it, and my reading glasses on top of the
  whole lot. To the left of the pile there's a coaster with my mug on it, and
  behind that a little stack of three more coasters.
requests:
  - text: "the dictionary"
    targets: ["dict-1"]
  - text: "my glasses"
    targets: ["glasses-1"]
  - text: "a coaster"
    targets: ["coaster-1", "coaster-2", "coaster-3", "coaster-4"]
  - text: "my mug"
    targets: ["mug-1"]
  - text: "the top paperback"
    targets: ["book-2"]
objects:
  - id: "dict-1"
    category: "dictionary"
    position: [0.350, 0.600, 0.040]
  - id: "book-1"
    category: "book"
    position: [0.350, 0.600, 0.095]
    rests_on: "dict-1"
    kind: "paperback"
  - id: "book-2"
    category: "book"
    position: [0.350, 0.600, 0.125]
    rests_on: "book-1"
    kind: "paperback"
  - id: "glasses-1"
    category: "glasses"
    position: [0.350, 0.600, 0.155]
    rests_on: "book-2"
    kind: "reading"
  - id: "coaster-1"
    category: "coaster"
    position: [0.100, 0.450, 0.003]
  - id: "mug-1"
    category: "mug"
    position: [0.100, 0.450, 0.055]
    rests_on: "coaster-1"
  - id: "coaster-2"
    category: "coaster"
    position: [0.100, 0.700, 0.003]
  - id: "coaster-3"
    category: "coaster"
    position: [0.100, 0.700, 0.009]
    rests_on: "coaster-2"
  - id: "coaster-4"
    category: "coaster"
    position: [0.100, 0.700, 0.015]
    rests_on: "coaster-3"
