name: r10b-typos-bedside
batch: "reading-r10b"
style: "typos"
description: >
  bedside tabel: lamp wiht a green shade at the back, my phnoe (charging),
  glases case which is empty bc the glasses are on my face lol, a glas of
  water, and two books, the top one is a libary book thats due back on
  tuesday. also a hair tie and some lip balm somwhere in front
requests:
  - text: the library book
    targets: [book-2]
  - text: pass me a book
    targets: [book-1, book-2]
  - text: the water
    targets: [glass-1]
  - text: my glasses please
    targets: []
  - text: lip balm
    targets: [balm-1]
  - text: my phone
    targets: [phone-1]
  - text: the glasses case
    targets: [case-1]
objects:
  - id: lamp-1
    category: lamp
    position: [0.0, 0.35, 0.18]
    shade: green
  - id: phone-1
    category: phone
    position: [-0.15, 0.25, 0.005]
    state: charging
  - id: case-1
    category: glasses case
    position: [0.15, 0.25, 0.02]
    state: empty
  - id: glass-1
    category: glass
    position: [0.15, 0.12, 0.06]
    contents: water
  - id: book-1
    category: book
    position: [-0.15, 0.1, 0.015]
  - id: book-2
    category: book
    position: [-0.15, 0.1, 0.045]
    rests_on: book-1
    kind: library book
    due: tuesday
  - id: tie-1
    category: hair tie
    position: [0.0, 0.05, 0.003]
  - id: balm-1
    category: lip balm
    position: [0.05, 0.06, 0.01]
