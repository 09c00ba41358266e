name: r11b-chatty-prose-bedside
batch: "reading-r11b"
style: "chatty-prose"
description: >
  My bedside table is a bit of a disaster zone, I'll admit it. I always mean to tidy it on
  Saturday morning and then I just never do. There's the lamp, obviously, the brass one my
  mum gave me when I first moved out, and next to it a glass of water that has probably been
  sitting there since Tuesday, so please don't drink that. My reading glasses are on top of
  a paperback I keep falling asleep over, a thriller, not that it's very thrilling at this
  rate. At the front there's a little dish with my two rings in it, the gold one and the
  silver one I only wear at weekends. My phone is charging at the back, and the alarm clock
  is shoved right over to the left because the light from it keeps me awake. Oh, and a tube
  of hand cream, the lavender one my friend swears by.
requests:
  - text: can you pass me my reading glasses
    targets: [glasses-1]
  - text: I want that book
    targets: [book-1]
  - text: bring me a ring
    targets: [ring-1, ring-2]
  - text: the silver ring
    targets: [ring-2]
  - text: hand cream please
    targets: [tube-1]
  - text: where's my watch, can you get it
    targets: []
objects:
  - {id: lamp-1, category: lamp, position: [0.1, 0.3, 0.2], material: brass}
  - {id: glass-1, category: glass, position: [0.18, 0.2, 0.06], contents: water}
  - {id: book-1, category: book, position: [0.0, 0.18, 0.015], kind: paperback, genre: thriller}
  - {id: glasses-1, category: glasses, position: [0.0, 0.18, 0.04], rests_on: book-1, kind: reading glasses}
  - {id: dish-1, category: dish, position: [0.05, 0.06, 0.015], size: little}
  - {id: ring-1, category: ring, position: [0.04, 0.06, 0.02], in: dish-1, color: gold}
  - {id: ring-2, category: ring, position: [0.06, 0.07, 0.02], in: dish-1, color: silver}
  - {id: phone-1, category: phone, position: [-0.05, 0.38, 0.005], state: charging}
  - {id: clock-1, category: alarm clock, position: [-0.2, 0.2, 0.05]}
  - {id: tube-1, category: tube, position: [0.2, 0.08, 0.015], contents: hand cream, scent: lavender}
