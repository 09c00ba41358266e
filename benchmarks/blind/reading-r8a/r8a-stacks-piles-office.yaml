name: r8a-stacks-piles-office
batch: "reading-r8a"
style: "stacks-piles"
description: >
  There are two piles on the office desk. The left one, from the bottom up: a thick dictionary, a
  red hardback, and a paperback with a torn cover, and someone has balanced a coffee mug on top of
  the lot. The right pile is three notebooks, all green; the top one is spiral-bound. Between the
  piles sits a ream of printer paper with the stapler lying on it, and there's a tape dispenser at
  the front.
requests:
  - text: get me the dictionary
    targets: [book-1]
  - text: the red book
    targets: [book-2]
  - text: a book
    targets: [book-1, book-2, book-3]
  - text: the spiral notebook
    targets: [notebook-3]
  - text: a green notebook
    targets: [notebook-1, notebook-2, notebook-3]
  - text: the printer paper
    targets: [ream-1]
  - text: the mug
    targets: [mug-1]
objects:
  - {id: book-1, category: book, position: [-0.30, 0.45, 0.03], kind: dictionary, thickness: thick}
  - {id: book-2, category: book, position: [-0.30, 0.45, 0.075], rests_on: book-1, color: red, kind: hardback}
  - {id: book-3, category: book, position: [-0.30, 0.45, 0.10], rests_on: book-2, kind: paperback, state: torn}
  - {id: mug-1, category: mug, position: [-0.30, 0.45, 0.16], rests_on: book-3, kind: coffee}
  - {id: notebook-1, category: notebook, position: [0.30, 0.45, 0.01], color: green}
  - {id: notebook-2, category: notebook, position: [0.30, 0.45, 0.03], rests_on: notebook-1, color: green}
  - {id: notebook-3, category: notebook, position: [0.30, 0.45, 0.05], rests_on: notebook-2, color: green, kind: spiral-bound}
  - {id: ream-1, category: ream, position: [0.00, 0.45, 0.025], contents: printer paper}
  - {id: stapler-1, category: stapler, position: [0.00, 0.45, 0.07], rests_on: ream-1}
  - {id: tape-dispenser-1, category: tape dispenser, position: [0.05, 0.15, 0.03]}
