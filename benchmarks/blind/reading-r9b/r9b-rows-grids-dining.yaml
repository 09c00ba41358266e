name: r9b-rows-grids-dining
batch: "reading-r9b"
style: "rows-grids"
description: >
  A row of five candles runs down the middle of the dining table. From left to right: red,
  red, white, red, white. The third one is unlit, all the others are burning. In front of the
  candles there's a line of three glasses, and the middle glass is chipped.
requests:
  - text: the third candle from the left
    targets: [candle-3]
  - text: a red candle
    targets: [candle-1, candle-2, candle-4]
  - text: the rightmost candle
    targets: [candle-5]
  - text: the unlit candle
    targets: [candle-3]
  - text: the chipped glass
    targets: [glass-2]
  - text: a glass that isn't chipped
    targets: [glass-1, glass-3]
objects:
  - {id: candle-1, category: candle, color: red, state: lit, position: [-0.4, 0.4, 0.1]}
  - {id: candle-2, category: candle, color: red, state: lit, position: [-0.2, 0.4, 0.1]}
  - {id: candle-3, category: candle, color: white, state: unlit, position: [0.0, 0.4, 0.1]}
  - {id: candle-4, category: candle, color: red, state: lit, position: [0.2, 0.4, 0.1]}
  - {id: candle-5, category: candle, color: white, state: lit, position: [0.4, 0.4, 0.1]}
  - {id: glass-1, category: glass, position: [-0.2, 0.2, 0.06]}
  - {id: glass-2, category: glass, state: chipped, position: [0.0, 0.2, 0.06]}
  - {id: glass-3, category: glass, position: [0.2, 0.2, 0.06]}
