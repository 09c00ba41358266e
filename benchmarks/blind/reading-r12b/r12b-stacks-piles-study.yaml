name: r12b-stacks-piles-study
batch: "reading-r12b"
style: "stacks-piles"
description: >
  On the study desk there's a tower of books. From the bottom up: a big atlas,
  a dictionary, a green notebook and a paperback novel, with a coaster sitting
  on the paperback and a mug on the coaster, which is asking for trouble. Beside
  the tower is a smaller pile, two magazines with a tablet lying on top of them.
requests:
  - text: I need the dictionary
    targets: [dictionary-1]
  - text: the paperback
    targets: [book-1]
  - text: grab a magazine
    targets: [magazine-1, magazine-2]
  - text: pass me the tablet
    targets: [tablet-1]
  - text: the mug on top
    targets: [mug-1]
  - text: the green notebook
    targets: [notebook-1]
objects:
  - id: atlas-1
    category: atlas
    position: [-0.1, 0.4, 0.02]
    size: big
  - id: dictionary-1
    category: dictionary
    position: [-0.1, 0.4, 0.065]
    rests_on: atlas-1
  - id: notebook-1
    category: notebook
    position: [-0.1, 0.4, 0.095]
    rests_on: dictionary-1
    color: green
  - id: book-1
    category: book
    position: [-0.1, 0.4, 0.115]
    rests_on: notebook-1
    kind: paperback
  - id: coaster-1
    category: coaster
    position: [-0.1, 0.4, 0.13]
    rests_on: book-1
  - id: mug-1
    category: mug
    position: [-0.1, 0.4, 0.18]
    rests_on: coaster-1
  - id: magazine-1
    category: magazine
    position: [0.2, 0.4, 0.003]
  - id: magazine-2
    category: magazine
    position: [0.2, 0.4, 0.008]
    rests_on: magazine-1
  - id: tablet-1
    category: tablet
    position: [0.2, 0.4, 0.015]
    rests_on: magazine-2
