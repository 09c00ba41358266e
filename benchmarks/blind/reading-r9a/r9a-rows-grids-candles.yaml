name: r9a-rows-grids-candles
batch: "reading-r9a"
style: "rows-grids"
description: >
  A row of five candles along the mantel-style sideboard, from left to right: red, red, white, blue,
  white. The third one is cracked. In front of them a line of three small glass holders, all empty.
requests:
  - text: a red candle
    targets: [candle-1, candle-2]
  - text: the cracked candle
    targets: [candle-3]
  - text: the white candle on the far right
    targets: [candle-5]
  - text: a white candle
    targets: [candle-3, candle-5]
  - text: the middle glass holder
    targets: [holder-2]
  - text: the second candle from the left
    targets: [candle-2]
objects:
  - id: candle-1
    category: candle
    position: [-0.40, 0.40, 0.10]
    color: red
  - id: candle-2
    category: candle
    position: [-0.20, 0.40, 0.10]
    color: red
  - id: candle-3
    category: candle
    position: [0.0, 0.40, 0.10]
    color: white
    state: cracked
  - id: candle-4
    category: candle
    position: [0.20, 0.40, 0.10]
    color: blue
  - id: candle-5
    category: candle
    position: [0.40, 0.40, 0.10]
    color: white
  - id: holder-1
    category: candle holder
    position: [-0.20, 0.20, 0.03]
    material: glass
    state: empty
  - id: holder-2
    category: candle holder
    position: [0.0, 0.20, 0.03]
    material: glass
    state: empty
  - id: holder-3
    category: candle holder
    position: [0.20, 0.20, 0.03]
    material: glass
    state: empty
