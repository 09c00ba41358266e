name: r14b-rows-grids-candles
batch: "reading-r14b"
style: "rows-grids"
description: >-
  The dining table is set for Saturday. Seven candles run in a line down the
  middle, left to right: white, white, red, white, red, red, white. The third
  one is taller than all the others. In front of the candles there are two rows
  of wine glasses, three in each row, and the middle glass in the back row has
  lipstick on the rim from when we tested the setup.
requests:
  - text: the third candle from the left
    targets: [candle-3]
  - text: a red candle
    targets: [candle-3, candle-5, candle-6]
  - text: the tall candle
    targets: [candle-3]
  - text: the last candle on the right
    targets: [candle-7]
  - text: a white candle
    targets: [candle-1, candle-2, candle-4, candle-7]
  - text: the glass with lipstick on it
    targets: [wine-glass-5]
  - text: a wine glass from the front row
    targets: [wine-glass-1, wine-glass-2, wine-glass-3]
objects:
  - id: candle-1
    category: candle
    position: [-0.45, 0.55, 0.10]
    color: white
    size: 1
  - id: candle-2
    category: candle
    position: [-0.30, 0.55, 0.10]
    color: white
    size: 1
  - id: candle-3
    category: candle
    position: [-0.15, 0.55, 0.14]
    color: red
    size: 2
  - id: candle-4
    category: candle
    position: [0.00, 0.55, 0.10]
    color: white
    size: 1
  - id: candle-5
    category: candle
    position: [0.15, 0.55, 0.10]
    color: red
    size: 1
  - id: candle-6
    category: candle
    position: [0.30, 0.55, 0.10]
    color: red
    size: 1
  - id: candle-7
    category: candle
    position: [0.45, 0.55, 0.10]
    color: white
    size: 1
  - id: wine-glass-1
    category: wine glass
    position: [-0.15, 0.20, 0.09]
  - id: wine-glass-2
    category: wine glass
    position: [0.00, 0.20, 0.09]
  - id: wine-glass-3
    category: wine glass
    position: [0.15, 0.20, 0.09]
  - id: wine-glass-4
    category: wine glass
    position: [-0.15, 0.35, 0.09]
  - id: wine-glass-5
    category: wine glass
    position: [0.00, 0.35, 0.09]
    rim: lipstick
  - id: wine-glass-6
    category: wine glass
    position: [0.15, 0.35, 0.09]
