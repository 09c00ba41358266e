name: r12a-rows-grids-candles
batch: "reading-r12a"
style: "rows-grids"
description: >
  For the party I've put six wine glasses in a line along the back of the
  table. Left to right they're red, red, white, empty, empty, and a rosé. In
  front of them runs a row of five candles: the third one has burnt out and is
  just a stub, the last one was never lit, and the rest are all lit. The
  corkscrew is at the far right end.
requests:
  - text: a glass of red
    targets: [glass-1, glass-2]
  - text: an empty glass
    targets: [glass-4, glass-5]
  - text: the rosé
    targets: [glass-6]
  - text: the third candle
    targets: [candle-3]
  - text: a candle that isn't lit
    targets: [candle-3, candle-5]
  - text: one of the lit candles
    targets: [candle-1, candle-2, candle-4]
  - text: the corkscrew
    targets: [corkscrew-1]
objects:
  - id: glass-1
    category: wine glass
    position: [-0.4, 0.6, 0.09]
    contents: red wine
  - id: glass-2
    category: wine glass
    position: [-0.24, 0.6, 0.09]
    contents: red wine
  - id: glass-3
    category: wine glass
    position: [-0.08, 0.6, 0.09]
    contents: white wine
  - id: glass-4
    category: wine glass
    position: [0.08, 0.6, 0.09]
    state: empty
  - id: glass-5
    category: wine glass
    position: [0.24, 0.6, 0.09]
    state: empty
  - id: glass-6
    category: wine glass
    position: [0.4, 0.6, 0.09]
    contents: rosé
  - id: candle-1
    category: candle
    position: [-0.36, 0.4, 0.08]
    state: lit
  - id: candle-2
    category: candle
    position: [-0.18, 0.4, 0.08]
    state: lit
  - id: candle-3
    category: candle
    position: [0.0, 0.4, 0.02]
    state: burnt out
  - id: candle-4
    category: candle
    position: [0.18, 0.4, 0.08]
    state: lit
  - id: candle-5
    category: candle
    position: [0.36, 0.4, 0.08]
    state: unlit
  - id: corkscrew-1
    category: corkscrew
    position: [0.58, 0.45, 0.01]
