name: r7a-chatty-prose-dining
batch: "reading-r7a"
style: "chatty-prose"
description: >
  Oh, the dining table is a bit of a disaster after Gran's eightieth last night, and honestly I haven't had the heart to clear it yet.
  What's left of the lemon cake is still sitting on the glass cake stand in the middle; nobody wanted seconds, which hurt my feelings a little, I'll admit.
  My husband left his reading glasses right at the front edge, as usual, next to a crumpled paper napkin.
  Three wine glasses are still out: two are empty and the one on the far right still has some red in it, which I'm fairly sure was Auntie Pat's because she never finishes anything.
  There's a blue gift bag near the back that Gran forgot to take home, bless her.
  On the left there are the two tall white candles, burned down to about halfway, with a box of matches beside them.
  Oh, and the dog's lead is on there too, don't ask me why.
requests:
  - text: can you grab me Auntie Pat's glass
    targets: [wine-glass-3]
  - text: bring me a wine glass
    targets: [wine-glass-1, wine-glass-2, wine-glass-3]
  - text: one of the empty glasses
    targets: [wine-glass-1, wine-glass-2]
  - text: I need the matches
    targets: [matches-1]
  - text: pass me a candle
    targets: [candle-1, candle-2]
  - text: my husband's glasses, please
    targets: [glasses-1]
  - text: the cake
    targets: [cake-1]
objects:
  - id: cake-stand-1
    category: cake stand
    material: glass
    position: [0.00, 0.40, 0.06]
  - id: cake-1
    category: cake
    flavor: lemon
    position: [0.00, 0.40, 0.15]
    rests_on: cake-stand-1
  - id: glasses-1
    category: glasses
    kind: reading
    position: [0.10, 0.05, 0.01]
  - id: napkin-1
    category: napkin
    material: paper
    state: crumpled
    position: [0.22, 0.07, 0.01]
  - id: wine-glass-1
    category: wine glass
    state: empty
    position: [0.15, 0.30, 0.10]
  - id: wine-glass-2
    category: wine glass
    state: empty
    position: [0.32, 0.35, 0.10]
  - id: wine-glass-3
    category: wine glass
    contents: red wine
    position: [0.50, 0.32, 0.10]
  - id: gift-bag-1
    category: gift bag
    color: blue
    position: [-0.20, 0.72, 0.12]
  - id: candle-1
    category: candle
    color: white
    height: tall
    state: half burned
    position: [-0.45, 0.45, 0.09]
  - id: candle-2
    category: candle
    color: white
    height: tall
    state: half burned
    position: [-0.38, 0.47, 0.09]
  - id: matches-1
    category: box
    contents: matches
    position: [-0.30, 0.40, 0.01]
  - id: lead-1
    category: dog lead
    position: [0.35, 0.55, 0.01]
