name: r4b-chatty-prose-dining
batch: "reading-r4b"
style: "chatty-prose"
description: >
  Oh gosh, the dining table is still a bit of a disaster from Sunday lunch, sorry
  about that. My sister-in-law brought her famous lemon cake, and what's left of it
  is sitting on the big white platter right in the middle, though honestly there's
  only about a slice and a half, my husband made sure of that. Someone, probably my
  nephew, left his glass of orange juice at the near left corner, half full, which
  is just asking for trouble. Over on the right there are two wine glasses, one
  still has a bit of red in it and the other one's empty, and squeezed between them
  is the gravy boat that nobody ever volunteers to wash. The salt and pepper are the
  little ceramic hens my mum gave us years ago, and they're at the back next to the
  candle, which is tall and cream coloured and burnt about halfway down. Oh! And my
  reading glasses are there too, folded up beside the platter, I spent the whole
  morning looking for them.
requests:
  - text: could you bring me the cake
    targets: [cake-1]
  - text: the empty wine glass
    targets: [wine-glass-2]
  - text: grab a wine glass for me
    targets: [wine-glass-1, wine-glass-2]
  - text: my nephew's juice
    targets: [glass-1]
  - text: the salt
    targets: [shaker-1]
  - text: one of the hens
    targets: [shaker-1, shaker-2]
  - text: have you seen my specs
    targets: [glasses-1]
objects:
  - {id: platter-1, category: platter, color: white, size: big, position: [0.0, 0.45, 0.015]}
  - {id: cake-1, category: cake, flavor: lemon, rests_on: platter-1, position: [0.0, 0.45, 0.06]}
  - {id: glass-1, category: glass, contents: orange juice, state: half full, position: [-0.50, 0.10, 0.06]}
  - {id: wine-glass-1, category: wine glass, contents: red wine, position: [0.38, 0.42, 0.09]}
  - {id: wine-glass-2, category: wine glass, state: empty, position: [0.52, 0.44, 0.09]}
  - {id: gravy-boat-1, category: gravy boat, position: [0.45, 0.43, 0.04]}
  - {id: shaker-1, category: salt shaker, material: ceramic, shape: hen, position: [-0.12, 0.72, 0.04]}
  - {id: shaker-2, category: pepper shaker, material: ceramic, shape: hen, position: [-0.06, 0.72, 0.04]}
  - {id: candle-1, category: candle, color: cream, height: tall, state: half burnt, position: [0.05, 0.74, 0.09]}
  - {id: glasses-1, category: reading glasses, state: folded, position: [0.20, 0.42, 0.01]}
