name: r10b-rows-grids-dining
batch: "reading-r10b"
style: "rows-grids"
description: >
  There's a row of five candles along the back of the dining table. From left
  to right they go white, white, red, white, red, and the second one has
  burnt right down to a stub. In front of them is a line of four wine glasses;
  the first and third are full, the other two are empty.
requests:
  - text: the third candle from the left
    targets: [candle-3]
  - text: a red candle
    targets: [candle-3, candle-5]
  - text: the stub
    targets: [candle-2]
  - text: a full glass
    targets: [glass-1, glass-3]
  - text: the glass on the far right
    targets: [glass-4]
  - text: the second candle from the right
    targets: [candle-4]
objects:
  - id: candle-1
    category: candle
    position: [-0.4, 0.75, 0.1]
    color: white
  - id: candle-2
    category: candle
    position: [-0.2, 0.75, 0.02]
    color: white
    state: stub
  - id: candle-3
    category: candle
    position: [0.0, 0.75, 0.1]
    color: red
  - id: candle-4
    category: candle
    position: [0.2, 0.75, 0.1]
    color: white
  - id: candle-5
    category: candle
    position: [0.4, 0.75, 0.1]
    color: red
  - id: glass-1
    category: wine glass
    position: [-0.3, 0.45, 0.09]
    state: full
  - id: glass-2
    category: wine glass
    position: [-0.1, 0.45, 0.09]
    state: empty
  - id: glass-3
    category: wine glass
    position: [0.1, 0.45, 0.09]
    state: full
  - id: glass-4
    category: wine glass
    position: [0.3, 0.45, 0.09]
    state: empty
