name: r10b-chatty-prose-bedside
batch: "reading-r10b"
style: "chatty-prose"
description: >
  Right, my bedside table, which is tiny, so don't expect a lot. The lamp is
  at the back and honestly I never switch it off because I hate waking up in
  the dark. In front of it there's a glass of water, about half full, from
  last night. The book is the crime novel my neighbour Pat lent me weeks ago,
  a paperback, and I feel awful because I still haven't got past chapter
  three. My phone is lying face down next to it, charging, and there's a tube
  of hand cream that I swear I use every night. Oh, and the little case with
  my earplugs in, because my husband snores like a tractor.
requests:
  - text: could you pass me the book
    targets: [book-1]
  - text: I need a drink
    targets: [glass-1]
  - text: my phone please
    targets: [phone-1]
  - text: the hand cream
    targets: [tube-1]
  - text: where are my earplugs
    targets: [case-1]
  - text: bring me my watch
    targets: []
objects:
  - id: lamp-1
    category: lamp
    position: [0.0, 0.35, 0.15]
  - id: glass-1
    category: glass
    position: [0.05, 0.15, 0.06]
    contents: water
    state: half full
  - id: book-1
    category: book
    position: [-0.15, 0.12, 0.015]
    kind: crime novel
    cover: paperback
    owner: pat
  - id: phone-1
    category: phone
    position: [-0.15, 0.28, 0.005]
    state: charging
  - id: tube-1
    category: tube
    position: [0.17, 0.25, 0.015]
    contents: hand cream
  - id: case-1
    category: case
    position: [0.15, 0.05, 0.01]
    size: little
    contents: earplugs
