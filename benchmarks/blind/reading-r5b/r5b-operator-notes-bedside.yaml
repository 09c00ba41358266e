name: r5b-operator-notes-bedside
batch: "reading-r5b"
style: "operator-notes"
description: >
  Bedside table, room 12. Water jug back left. Plastic cup directly in front of
  the jug, half full. Reading lamp back right, switched on. Pill organiser centre
  front, lid closed. Two books stacked front right: paperback at the bottom,
  hardback on top of it. Glasses case, closed, resting on the hardback. TV
  remote to the left of the books, between them and the pill organiser.
requests:
  - text: the paperback
    targets: [book-1]
  - text: a book
    targets: [book-1, book-2]
  - text: the remote
    targets: [remote-1]
  - text: the cup
    targets: [cup-1]
  - text: glasses case please
    targets: [case-1]
objects:
  - {id: jug-1, category: jug, position: [-0.18, 0.32, 0.10], contents: water}
  - {id: cup-1, category: cup, position: [-0.18, 0.18, 0.05], material: plastic, state: half full}
  - {id: lamp-1, category: lamp, position: [0.18, 0.32, 0.20], kind: reading, state: "on"}
  - {id: organiser-1, category: pill organiser, position: [-0.02, 0.08, 0.02], state: closed}
  - {id: book-1, category: book, position: [0.18, 0.10, 0.01], kind: paperback}
  - {id: book-2, category: book, position: [0.18, 0.10, 0.04], rests_on: book-1, kind: hardback}
  - {id: case-1, category: glasses case, position: [0.18, 0.10, 0.07], rests_on: book-2, state: closed}
  - {id: remote-1, category: remote, position: [0.08, 0.09, 0.01], kind: tv}
