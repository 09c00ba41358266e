name: r4b-chatty-prose-bedside
batch: "reading-r4b"
style: "chatty-prose"
description: >
  My bedside table is tiny, honestly I don't know how I cram so much onto it. The
  lamp's at the back, obviously, the one with the wobbly shade I keep promising
  myself I'll replace. In front of it is the glass of water I pour every single
  night and never drink. I'm halfway through a crime novel right now (no spoilers,
  but my money's on the gardener) and it's lying face down on the right with my
  phone on top of it, because I fell asleep scrolling again, don't judge me. On the
  left there's a little dish where I drop my rings before bed, and at the moment
  there are two in it: my wedding ring and the silver one with the blue stone that
  my grandmother left me. There's a tube of hand cream too, and a packet of tissues,
  since I've had this awful cold all week.
requests:
  - text: can you grab my phone
    targets: [phone-1]
  - text: the book I'm reading
    targets: [book-1]
  - text: my grandmother's ring
    targets: [ring-2]
  - text: bring me a ring
    targets: [ring-1, ring-2]
  - text: I need a tissue
    targets: [tissues-1]
  - text: hand cream
    targets: [tube-1]
objects:
  - {id: lamp-1, category: lamp, state: wobbly shade, position: [0.0, 0.35, 0.20]}
  - {id: glass-1, category: glass, contents: water, position: [0.0, 0.22, 0.06]}
  - {id: book-1, category: book, kind: crime novel, state: face down, position: [0.15, 0.15, 0.015]}
  - {id: phone-1, category: phone, rests_on: book-1, position: [0.15, 0.15, 0.035]}
  - {id: dish-1, category: dish, size: little, position: [-0.15, 0.15, 0.01]}
  - {id: ring-1, category: ring, kind: wedding, in: dish-1, position: [-0.16, 0.15, 0.015]}
  - {id: ring-2, category: ring, color: silver, stone: blue, in: dish-1, position: [-0.13, 0.16, 0.015]}
  - {id: tube-1, category: tube, contents: hand cream, position: [-0.10, 0.30, 0.02]}
  - {id: tissues-1, category: packet, contents: tissues, position: [0.14, 0.32, 0.02]}
