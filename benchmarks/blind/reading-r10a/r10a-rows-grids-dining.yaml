name: r10a-rows-grids-dining
batch: "reading-r10a"
style: "rows-grids"
description: >
  Down the middle of the dining table runs a line of five pillar candles. Left to right they
  go white, white, red, white, red. The second one has burned about halfway down; the rest
  are brand new. In front of them is a row of four wine glasses, and the one on the far right
  has a chip in the rim. A bowl of oranges sits at the far end of the table.
requests:
  - text: the third candle from the left
    targets: [candle-3]
  - text: a red candle
    targets: [candle-3, candle-5]
  - text: the candle that's half burned
    targets: [candle-2]
  - text: a wine glass that isn't chipped
    targets: [glass-1, glass-2, glass-3]
  - text: the chipped glass
    targets: [glass-4]
  - text: the white candle furthest to the right
    targets: [candle-4]
  - text: the oranges
    targets: [bowl-1]
objects:
  - id: candle-1
    category: candle
    position: [-0.4, 0.45, 0.08]
    kind: pillar
    color: white
    state: new
  - id: candle-2
    category: candle
    position: [-0.2, 0.45, 0.05]
    kind: pillar
    color: white
    state: half burned
  - id: candle-3
    category: candle
    position: [0.0, 0.45, 0.08]
    kind: pillar
    color: red
    state: new
  - id: candle-4
    category: candle
    position: [0.2, 0.45, 0.08]
    kind: pillar
    color: white
    state: new
  - id: candle-5
    category: candle
    position: [0.4, 0.45, 0.08]
    kind: pillar
    color: red
    state: new
  - id: glass-1
    category: wine glass
    position: [-0.3, 0.25, 0.1]
  - id: glass-2
    category: wine glass
    position: [-0.1, 0.25, 0.1]
  - id: glass-3
    category: wine glass
    position: [0.1, 0.25, 0.1]
  - id: glass-4
    category: wine glass
    position: [0.3, 0.25, 0.1]
    state: chipped
  - id: bowl-1
    category: bowl
    position: [0.0, 0.72, 0.05]
    contents: oranges
