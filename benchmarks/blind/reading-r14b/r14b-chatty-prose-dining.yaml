name: r14b-chatty-prose-dining
batch: "reading-r14b"
style: "chatty-prose"
description: >-
  Oh, you should have seen the dining table after Maria's birthday dinner last
  night - we never got around to clearing it because everyone stayed until
  nearly one, which I suppose means it was a good party. The big glass salad
  bowl is still sitting in the middle, completely empty now, and next to it is
  the cake stand with what's left of the lemon cake on it, maybe a third. My
  grandmother's silver candlesticks are at either end, one on the left and one
  on the right, and honestly they need polishing before anyone sees them in
  daylight. Somebody left two wine glasses near the front, one still half full
  of red (probably Tom's, he never finishes anything) and the other one empty.
  There's a stack of three dirty dessert plates at the back on the right, and a
  crumpled blue linen napkin that I think belongs to my sister. And the pepper
  grinder, which has been missing for a week, turned up right beside the salad
  bowl, of all places!
requests:
  - text: could you bring me the candlestick on the left
    targets: [candlestick-1]
  - text: a wine glass
    targets: [wine-glass-1, wine-glass-2]
  - text: the glass that still has wine in it
    targets: [wine-glass-1]
  - text: the plate on top
    targets: [plate-3]
  - text: pass me the salt shaker
    targets: []
  - text: I'll take the rest of the cake
    targets: [cake-1]
  - text: the pepper grinder
    targets: [grinder-1]
objects:
  - id: salad-bowl-1
    category: bowl
    position: [0.00, 0.50, 0.06]
    kind: salad
    material: glass
    size: big
    state: empty
  - id: cake-stand-1
    category: cake stand
    position: [0.20, 0.50, 0.06]
  - id: cake-1
    category: cake
    position: [0.20, 0.50, 0.14]
    rests_on: cake-stand-1
    flavor: lemon
    state: leftover
  - id: candlestick-1
    category: candlestick
    position: [-0.55, 0.45, 0.12]
    material: silver
  - id: candlestick-2
    category: candlestick
    position: [0.55, 0.45, 0.12]
    material: silver
  - id: wine-glass-1
    category: wine glass
    position: [-0.10, 0.15, 0.09]
    contents: red wine
    state: half full
  - id: wine-glass-2
    category: wine glass
    position: [0.05, 0.15, 0.09]
    state: empty
  - id: plate-1
    category: plate
    position: [0.40, 0.70, 0.01]
    kind: dessert
    state: dirty
  - id: plate-2
    category: plate
    position: [0.40, 0.70, 0.03]
    rests_on: plate-1
    kind: dessert
    state: dirty
  - id: plate-3
    category: plate
    position: [0.40, 0.70, 0.05]
    rests_on: plate-2
    kind: dessert
    state: dirty
  - id: napkin-1
    category: napkin
    position: [-0.30, 0.30, 0.01]
    color: blue
    material: linen
    state: crumpled
  - id: grinder-1
    category: pepper grinder
    position: [-0.12, 0.52, 0.08]
