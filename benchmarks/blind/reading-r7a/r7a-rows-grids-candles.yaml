name: r7a-rows-grids-candles
batch: "reading-r7a"
style: "rows-grids"
description: >
  Down the middle of the dining table there's a line of six candles, left to right: red, red, blue, white, white, red.
  The third one is broken in half, and the second white one has never been lit.
  At the right-hand end there are four napkin rings set out in a little square, two by two: the front two are gold and the back two are silver.
requests:
  - text: the third candle from the left
    targets: [candle-3]
  - text: a red candle
    targets: [candle-1, candle-2, candle-6]
  - text: pass me the candle that's never been lit
    targets: [candle-5]
  - text: a gold napkin ring
    targets: [ring-1, ring-2]
  - text: the back right napkin ring
    targets: [ring-4]
  - text: the last candle on the right
    targets: [candle-6]
  - text: a white candle
    targets: [candle-4, candle-5]
objects:
  - id: candle-1
    category: candle
    color: red
    position: [-0.50, 0.40, 0.08]
  - id: candle-2
    category: candle
    color: red
    position: [-0.35, 0.40, 0.08]
  - id: candle-3
    category: candle
    color: blue
    state: broken
    position: [-0.20, 0.40, 0.05]
  - id: candle-4
    category: candle
    color: white
    position: [-0.05, 0.40, 0.08]
  - id: candle-5
    category: candle
    color: white
    state: unlit
    position: [0.10, 0.40, 0.08]
  - id: candle-6
    category: candle
    color: red
    position: [0.25, 0.40, 0.08]
  - id: ring-1
    category: napkin ring
    color: gold
    position: [0.45, 0.30, 0.02]
  - id: ring-2
    category: napkin ring
    color: gold
    position: [0.55, 0.30, 0.02]
  - id: ring-3
    category: napkin ring
    color: silver
    position: [0.45, 0.45, 0.02]
  - id: ring-4
    category: napkin ring
    color: silver
    position: [0.55, 0.45, 0.02]
