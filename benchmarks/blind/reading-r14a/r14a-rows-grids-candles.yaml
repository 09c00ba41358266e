name: r14a-rows-grids-candles
batch: "reading-r14a"
style: "rows-grids"
description: >
  Down the middle of the dining table there's a line of five candles, from
  left to right: red, red, white, red, white. The third one is snapped in
  half. Behind them stand three glass vases in a row, getting taller from
  left to right.
requests:
  - text: the third candle from the left
    targets: [candle-3]
  - text: a red candle
    targets: [candle-1, candle-2, candle-4]
  - text: the white candle that isn't broken
    targets: [candle-5]
  - text: the tallest vase
    targets: [vase-3]
  - text: a vase
    targets: [vase-1, vase-2, vase-3]
  - text: second candle from the right
    targets: [candle-4]
objects:
  - id: candle-1
    category: candle
    position: [-0.40, 0.35, 0.10]
    color: red
  - id: candle-2
    category: candle
    position: [-0.20, 0.35, 0.10]
    color: red
  - id: candle-3
    category: candle
    position: [0.0, 0.35, 0.05]
    color: white
    state: snapped in half
  - id: candle-4
    category: candle
    position: [0.20, 0.35, 0.10]
    color: red
  - id: candle-5
    category: candle
    position: [0.40, 0.35, 0.10]
    color: white
  - id: vase-1
    category: vase
    position: [-0.25, 0.60, 0.08]
    material: glass
    size: 1
  - id: vase-2
    category: vase
    position: [0.0, 0.60, 0.11]
    material: glass
    size: 2
  - id: vase-3
    category: vase
    position: [0.25, 0.60, 0.14]
    material: glass
    size: 3
