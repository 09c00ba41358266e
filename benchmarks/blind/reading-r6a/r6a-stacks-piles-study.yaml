name: r6a-stacks-piles-study
batch: "reading-r6a"
style: "stacks-piles"
description: >
  Study desk. On the left there's a stack of books; from the bottom up: a big atlas, a blue
  dictionary, two paperbacks, and a spiral notebook on top of the lot. Four cork coasters in a
  little pile near the front. On the right, three red plastic cups stacked into each other like a
  tower.
requests:
  - text: "the atlas"
    targets: [book-1]
  - text: "the blue dictionary"
    targets: [book-2]
  - text: "a paperback"
    targets: [book-3, book-4]
  - text: "the notebook"
    targets: [notebook-1]
  - text: "a coaster"
    targets: [coaster-1, coaster-2, coaster-3, coaster-4]
  - text: "the top cup"
    targets: [cup-3]
  - text: "the cup at the bottom"
    targets: [cup-1]
objects:
  - id: book-1
    category: book
    position: [-0.3, 0.5, 0.02]
    kind: atlas
    size: big
  - id: book-2
    category: book
    position: [-0.3, 0.5, 0.065]
    rests_on: book-1
    kind: dictionary
    color: blue
  - id: book-3
    category: book
    position: [-0.3, 0.5, 0.1]
    rests_on: book-2
    kind: paperback
  - id: book-4
    category: book
    position: [-0.3, 0.5, 0.12]
    rests_on: book-3
    kind: paperback
  - id: notebook-1
    category: notebook
    position: [-0.3, 0.5, 0.135]
    rests_on: book-4
    kind: spiral
  - id: coaster-1
    category: coaster
    position: [0.0, 0.15, 0.003]
    material: cork
  - id: coaster-2
    category: coaster
    position: [0.0, 0.15, 0.009]
    rests_on: coaster-1
    material: cork
  - id: coaster-3
    category: coaster
    position: [0.0, 0.15, 0.015]
    rests_on: coaster-2
    material: cork
  - id: coaster-4
    category: coaster
    position: [0.0, 0.15, 0.021]
    rests_on: coaster-3
    material: cork
  - id: cup-1
    category: cup
    position: [0.35, 0.5, 0.06]
    color: red
    material: plastic
  - id: cup-2
    category: cup
    position: [0.35, 0.5, 0.075]
    rests_on: cup-1
    color: red
    material: plastic
  - id: cup-3
    category: cup
    position: [0.35, 0.5, 0.09]
    rests_on: cup-2
    color: red
    material: plastic
