name: r14a-chatty-prose-bedside
batch: "reading-r14a"
style: "chatty-prose"
description: >
  I'm typing this from bed, because my back has been absolutely awful all
  week and I'm not moving unless I really have to. The little bedside table
  is within reach, more or less. The lamp's at the back, obviously, and in
  front of it is a glass of water I poured last night and never touched. My
  reading glasses are folded up next to that - I keep knocking them off in
  my sleep, so I've got into the habit of pushing them further over to the
  left. There's a couple of books piled up too: the library one on the
  bottom, which is overdue, don't tell anyone, and the paperback thriller my
  neighbour lent me sitting on top of it. My phone's face down by the edge.
  Then there's the tub of hand cream, a tiny alarm clock that I never
  actually set anymore, and a strip of ibuprofen that is, frankly, the most
  important thing on there this week.
requests:
  - text: can you pass me my glasses
    targets: [glasses-1]
  - text: I want something to read
    targets: [book-1, book-2]
  - text: the library book, I should really return it
    targets: [book-1]
  - text: some water please
    targets: [glass-1]
  - text: the hand cream
    targets: [tub-1]
  - text: a painkiller
    targets: [pack-1]
objects:
  - id: lamp-1
    category: lamp
    position: [0.0, 0.38, 0.18]
  - id: glass-1
    category: glass
    position: [0.02, 0.25, 0.06]
    contents: water
  - id: glasses-1
    category: glasses
    position: [-0.18, 0.24, 0.01]
    kind: reading
    state: folded
  - id: book-1
    category: book
    position: [0.16, 0.30, 0.015]
    kind: library
    state: overdue
  - id: book-2
    category: book
    position: [0.16, 0.30, 0.04]
    rests_on: book-1
    kind: paperback thriller
  - id: phone-1
    category: phone
    position: [0.05, 0.05, 0.005]
    state: face down
  - id: tub-1
    category: tub
    position: [-0.12, 0.10, 0.025]
    contents: hand cream
  - id: clock-1
    category: alarm clock
    position: [-0.15, 0.38, 0.04]
    size: tiny
  - id: pack-1
    category: blister pack
    position: [0.18, 0.10, 0.003]
    contents: ibuprofen
