name: r7b-rows-grids-candles
batch: "reading-r7b"
style: "rows-grids"
description: >
  Down the middle of the dining table there's a line of five candles, from
  left to right: red, red, white, red, white. The third one isn't lit; all the
  others are. In front of the candles is a row of four wine glasses, and the
  second from the left has a crack in it.
requests:
  - text: the third candle from the left
    targets: [candle-3]
  - text: a white candle
    targets: [candle-3, candle-5]
  - text: the unlit candle
    targets: [candle-3]
  - text: a red candle
    targets: [candle-1, candle-2, candle-4]
  - text: the cracked glass
    targets: [glass-2]
  - text: the wine glass on the far right
    targets: [glass-4]
objects:
  - id: candle-1
    category: candle
    position: [-0.4, 0.50, 0.10]
    color: red
    state: lit
  - id: candle-2
    category: candle
    position: [-0.2, 0.50, 0.10]
    color: red
    state: lit
  - id: candle-3
    category: candle
    position: [0.0, 0.50, 0.10]
    color: white
    state: unlit
  - id: candle-4
    category: candle
    position: [0.2, 0.50, 0.10]
    color: red
    state: lit
  - id: candle-5
    category: candle
    position: [0.4, 0.50, 0.10]
    color: white
    state: lit
  - id: glass-1
    category: wine glass
    position: [-0.3, 0.30, 0.09]
  - id: glass-2
    category: wine glass
    position: [-0.1, 0.30, 0.09]
    state: cracked
  - id: glass-3
    category: wine glass
    position: [0.1, 0.30, 0.09]
  - id: glass-4
    category: wine glass
    position: [0.3, 0.30, 0.09]
