name: r5b-rows-grids-candles
batch: "reading-r5b"
style: "rows-grids"
description: >
  Seven candles stand in a straight line across the dining table. From left to
  right they go red, red, white, red, white, white, gold. The third one is
  cracked down the side, and the last white one has burnt right down to a stub.
  A lighter is lying just in front of the gold one.
requests:
  - text: the third candle from the left
    targets: [candle-3]
  - text: a red candle
    targets: [candle-1, candle-2, candle-4]
  - text: the gold candle
    targets: [candle-7]
  - text: the cracked one
    targets: [candle-3]
  - text: the second white candle
    targets: [candle-5]
  - text: the lighter
    targets: [lighter-1]
  - text: the stubby white one on the right
    targets: [candle-6]
objects:
  - {id: candle-1, category: candle, position: [-0.45, 0.40, 0.10], color: red}
  - {id: candle-2, category: candle, position: [-0.30, 0.40, 0.10], color: red}
  - {id: candle-3, category: candle, position: [-0.15, 0.40, 0.10], color: white, state: cracked}
  - {id: candle-4, category: candle, position: [0.00, 0.40, 0.10], color: red}
  - {id: candle-5, category: candle, position: [0.15, 0.40, 0.10], color: white}
  - {id: candle-6, category: candle, position: [0.30, 0.40, 0.02], color: white, state: stub}
  - {id: candle-7, category: candle, position: [0.45, 0.40, 0.10], color: gold}
  - {id: lighter-1, category: lighter, position: [0.45, 0.30, 0.01]}
