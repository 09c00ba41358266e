name: r7a-stacks-piles-office
batch: "reading-r7a"
style: "stacks-piles"
description: >
  There are two piles of books on my desk.
  The left pile, bottom to top, is a big hardback atlas, a red dictionary, two paperbacks, and then my coffee mug balanced right on the top of it all.
  The right pile is just three spiral notebooks: blue, blue and black, counting from the bottom.
  My phone is lying face down in between the two piles.
requests:
  - text: a paperback
    targets: [paperback-1, paperback-2]
  - text: the dictionary please
    targets: [dictionary-1]
  - text: the black notebook
    targets: [notebook-3]
  - text: one of the blue notebooks
    targets: [notebook-1, notebook-2]
  - text: I need the atlas
    targets: [atlas-1]
  - text: my mug
    targets: [mug-1]
  - text: a book
    targets: [atlas-1, dictionary-1, paperback-1, paperback-2]
objects:
  - id: atlas-1
    category: atlas
    kind: hardback
    position: [-0.35, 0.40, 0.02]
  - id: dictionary-1
    category: dictionary
    color: red
    position: [-0.35, 0.40, 0.065]
    rests_on: atlas-1
  - id: paperback-1
    category: book
    kind: paperback
    position: [-0.35, 0.40, 0.10]
    rests_on: dictionary-1
  - id: paperback-2
    category: book
    kind: paperback
    position: [-0.35, 0.40, 0.12]
    rests_on: paperback-1
  - id: mug-1
    category: mug
    kind: coffee
    position: [-0.35, 0.40, 0.18]
    rests_on: paperback-2
  - id: notebook-1
    category: notebook
    kind: spiral
    color: blue
    position: [0.35, 0.40, 0.005]
  - id: notebook-2
    category: notebook
    kind: spiral
    color: blue
    position: [0.35, 0.40, 0.015]
    rests_on: notebook-1
  - id: notebook-3
    category: notebook
    kind: spiral
    color: black
    position: [0.35, 0.40, 0.025]
    rests_on: notebook-2
  - id: phone-1
    category: phone
    state: face down
    position: [0.00, 0.40, 0.005]
