name: r9b-chatty-prose-bedside
batch: "reading-r9b"
style: "chatty-prose"
description: >
  My bedside table, ugh, don't judge. I read until two in the morning again so the book's
  still lying open face down, a fat paperback, and on top of it is my reading glasses, which
  I'm always losing. There's a glass of water I keep meaning to take back to the kitchen,
  well actually there are two glasses, one's water and the other one had orange juice this
  morning and is now just sticky and empty. The lamp's at the back obviously. My phone is
  charging on the left and my hand cream, the little lavender tube, is somewhere near the
  front. Also a hair tie. Always a hair tie.
requests:
  - text: pass me my glasses
    targets: [glasses-1]
  - text: can you get me the book
    targets: [book-1]
  - text: take the empty glass away
    targets: [glass-2]
  - text: a glass
    targets: [glass-1, glass-2]
  - text: my hand cream
    targets: [cream-1]
  - text: the hair tie
    targets: [tie-1]
objects:
  - {id: book-1, category: book, kind: paperback, state: open, position: [0.0, 0.2, 0.02]}
  - {id: glasses-1, category: reading glasses, rests_on: book-1, position: [0.0, 0.2, 0.05]}
  - {id: glass-1, category: glass, contents: water, position: [0.2, 0.3, 0.06]}
  - {id: glass-2, category: glass, state: empty, position: [0.25, 0.22, 0.06]}
  - {id: lamp-1, category: lamp, position: [0.05, 0.45, 0.2]}
  - {id: phone-1, category: phone, state: charging, position: [-0.25, 0.25, 0.01]}
  - {id: cream-1, category: hand cream, kind: tube, scent: lavender, position: [0.1, 0.05, 0.01]}
  - {id: tie-1, category: hair tie, position: [-0.1, 0.1, 0.01]}
