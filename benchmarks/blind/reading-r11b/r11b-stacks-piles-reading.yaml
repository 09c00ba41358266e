name: r11b-stacks-piles-reading
batch: "reading-r11b"
style: "stacks-piles"
description: >
  Reading table in the study, three piles. Left pile is two hardbacks, the red one underneath
  and a green one on it. The middle pile, bottom up, goes dictionary, a thin paperback, a
  spiral notebook, and my phone balanced on the very top. On the right there's just an atlas
  lying flat with a coffee cup standing on it, which I know is asking for trouble.
requests:
  - text: get me the dictionary
    targets: [dictionary-1]
  - text: a hardback
    targets: [book-1, book-2]
  - text: the green book
    targets: [book-2]
  - text: my phone
    targets: [phone-1]
  - text: the atlas
    targets: [atlas-1]
  - text: any book will do
    targets: [book-1, book-2, dictionary-1, book-3, atlas-1]
  - text: the notebook
    targets: [notebook-1]
objects:
  - {id: book-1, category: book, position: [-0.4, 0.35, 0.02], color: red, kind: hardback}
  - {id: book-2, category: book, position: [-0.4, 0.35, 0.06], rests_on: book-1, color: green, kind: hardback}
  - {id: dictionary-1, category: dictionary, position: [0.0, 0.35, 0.03]}
  - {id: book-3, category: book, position: [0.0, 0.35, 0.065], rests_on: dictionary-1, kind: paperback, thickness: thin}
  - {id: notebook-1, category: notebook, position: [0.0, 0.35, 0.08], rests_on: book-3, kind: spiral}
  - {id: phone-1, category: phone, position: [0.0, 0.35, 0.09], rests_on: notebook-1}
  - {id: atlas-1, category: atlas, position: [0.4, 0.35, 0.015]}
  - {id: cup-1, category: cup, position: [0.4, 0.35, 0.08], rests_on: atlas-1, kind: coffee cup}
