name: r6a-rows-grids-candles
batch: "reading-r6a"
style: "rows-grids"
description: >
  Down the middle of the dining table there's a row of five candles. From left to right: red, red,
  white, red, white. The third one has burnt right down, the others are barely used. Behind them
  is a line of three little vases; the one on the right is chipped.
requests:
  - text: "the third candle from the left"
    targets: [candle-3]
  - text: "a red candle"
    targets: [candle-1, candle-2, candle-4]
  - text: "the white candle on the right"
    targets: [candle-5]
  - text: "the second candle from the right"
    targets: [candle-4]
  - text: "the chipped vase"
    targets: [vase-3]
  - text: "a vase"
    targets: [vase-1, vase-2, vase-3]
objects:
  - id: candle-1
    category: candle
    position: [-0.4, 0.45, 0.1]
    color: red
    state: barely used
  - id: candle-2
    category: candle
    position: [-0.2, 0.45, 0.1]
    color: red
    state: barely used
  - id: candle-3
    category: candle
    position: [0.0, 0.45, 0.02]
    color: white
    state: burnt down
  - id: candle-4
    category: candle
    position: [0.2, 0.45, 0.1]
    color: red
    state: barely used
  - id: candle-5
    category: candle
    position: [0.4, 0.45, 0.1]
    color: white
    state: barely used
  - id: vase-1
    category: vase
    position: [-0.2, 0.65, 0.08]
    size: little
  - id: vase-2
    category: vase
    position: [0.0, 0.65, 0.08]
    size: little
  - id: vase-3
    category: vase
    position: [0.2, 0.65, 0.08]
    size: little
    state: chipped
