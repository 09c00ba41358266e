name: r4b-stacks-piles-study
batch: "reading-r4b"
style: "stacks-piles"
description: >
  There's a pile of books on the desk: a fat dictionary at the bottom, then a
  paperback thriller, then a thin spiral notebook, and balanced on top of the whole
  thing my glasses case. Beside the pile are two coasters stacked, a cork one under
  a slate one, with a mug sitting on the slate. Further back there's a second,
  smaller pile that's just magazines, three of them; the middle one is this month's.
requests:
  - text: the dictionary
    targets: [dictionary-1]
  - text: a book
    targets: [dictionary-1, book-1]
  - text: my glasses case
    targets: [case-1]
  - text: the cork coaster
    targets: [coaster-1]
  - text: this month's magazine
    targets: [magazine-2]
  - text: a magazine
    targets: [magazine-1, magazine-2, magazine-3]
  - text: the mug
    targets: [mug-1]
objects:
  - {id: dictionary-1, category: dictionary, thickness: fat, position: [-0.20, 0.35, 0.04]}
  - {id: book-1, category: book, kind: paperback, genre: thriller, rests_on: dictionary-1, position: [-0.20, 0.35, 0.09]}
  - {id: notebook-1, category: notebook, thickness: thin, binding: spiral, rests_on: book-1, position: [-0.20, 0.35, 0.115]}
  - {id: case-1, category: glasses case, rests_on: notebook-1, position: [-0.20, 0.35, 0.14]}
  - {id: coaster-1, category: coaster, material: cork, position: [0.05, 0.35, 0.003]}
  - {id: coaster-2, category: coaster, material: slate, rests_on: coaster-1, position: [0.05, 0.35, 0.009]}
  - {id: mug-1, category: mug, rests_on: coaster-2, position: [0.05, 0.35, 0.06]}
  - {id: magazine-1, category: magazine, position: [0.25, 0.70, 0.003]}
  - {id: magazine-2, category: magazine, issue: this month's, rests_on: magazine-1, position: [0.25, 0.70, 0.009]}
  - {id: magazine-3, category: magazine, rests_on: magazine-2, position: [0.25, 0.70, 0.015]}
