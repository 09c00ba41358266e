name: r8b-rows-grids-candles
batch: "reading-r8b"
style: "rows-grids"
description: >
  Seven candles stand in a line down the middle of the dining table. From
  left to right they go white, white, red, white, red, red, gold. The third
  one is cracked near the base, and the last red one has never been lit. In
  front of the row there are two boxes of matches, one at each end.
requests:
  - text: the cracked candle
    targets: [candle-3]
  - text: a red candle
    targets: [candle-3, candle-5, candle-6]
  - text: the third candle from the left
    targets: [candle-3]
  - text: the second one from the right
    targets: [candle-6]
  - text: the gold candle
    targets: [candle-7]
  - text: a white candle
    targets: [candle-1, candle-2, candle-4]
  - text: some matches
    targets: [matchbox-1, matchbox-2]
objects:
  - id: candle-1
    category: candle
    color: white
    position: [-0.45, 0.45, 0.1]
  - id: candle-2
    category: candle
    color: white
    position: [-0.3, 0.45, 0.1]
  - id: candle-3
    category: candle
    color: red
    state: cracked
    position: [-0.15, 0.45, 0.1]
  - id: candle-4
    category: candle
    color: white
    position: [-0.0, 0.45, 0.1]
  - id: candle-5
    category: candle
    color: red
    position: [0.15, 0.45, 0.1]
  - id: candle-6
    category: candle
    color: red
    state: never lit
    position: [0.3, 0.45, 0.1]
  - id: candle-7
    category: candle
    color: gold
    position: [0.45, 0.45, 0.1]
  - id: matchbox-1
    category: matchbox
    position: [-0.45, 0.25, 0.01]
  - id: matchbox-2
    category: matchbox
    position: [0.45, 0.25, 0.01]
