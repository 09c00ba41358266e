name: r9a-chatty-prose-dining
batch: "reading-r9a"
style: "chatty-prose"
description: >
  Oh, the dining table is a bit of a mess tonight, sorry about that — we had my sister over and
  nobody felt like clearing up after such a long dinner. There's still the big white serving dish
  in the middle with some of the roast potatoes left in it, which honestly I'm saving for tomorrow's
  lunch. My husband left his wine glass at the far end, it's still about half full because he got a
  phone call and never came back to it. Next to it there's the empty one that was my sister's.
  On the left side there's the salt and pepper, the little wooden ones we got as a wedding present,
  and a jug of water that's mostly gone now. Oh, and the candle! The tall green candle in the brass
  holder is still there, I blew it out around ten. Somewhere near the front there's a napkin that
  someone folded into a swan, I think it was my niece, she's so proud of it, please don't crush it.
requests:
  - text: can you bring me the wine glass that still has wine in it
    targets: [glass-1]
  - text: a wine glass
    targets: [glass-1, glass-2]
  - text: pass the salt
    targets: [salt-1]
  - text: the napkin swan
    targets: [napkin-1]
  - text: the candle
    targets: [candle-1]
  - text: the dish with the potatoes
    targets: [dish-1]
objects:
  - id: dish-1
    category: serving dish
    position: [0.0, 0.50, 0.04]
    color: white
    size: 2
    contents: roast potatoes
  - id: glass-1
    category: wine glass
    position: [0.10, 0.90, 0.09]
    state: half full
  - id: glass-2
    category: wine glass
    position: [0.20, 0.90, 0.09]
    state: empty
  - id: salt-1
    category: salt shaker
    position: [-0.50, 0.45, 0.05]
    material: wooden
  - id: pepper-1
    category: pepper shaker
    position: [-0.45, 0.45, 0.05]
    material: wooden
  - id: jug-1
    category: jug
    position: [-0.50, 0.60, 0.10]
    contents: water
    state: mostly empty
  - id: candle-1
    category: candle
    position: [0.15, 0.55, 0.15]
    rests_on: holder-1
    color: green
    size: 2
  - id: holder-1
    category: candle holder
    position: [0.15, 0.55, 0.02]
    material: brass
  - id: napkin-1
    category: napkin
    position: [0.05, 0.12, 0.04]
    state: folded into a swan
