name: "r3a-rows-grids-candles"
style: "rows-grids"
batch: "reading-r3a"
description: >
  On the side table there are five candles in a row along the front, left to
  right. The second and fourth are lit, the others aren't. Behind them is a row
  of three small vases: blue, white, blue.
requests:
  - text: "a lit candle"
    targets: ["candle-2", "candle-4"]
  - text: "the candle on the far right"
    targets: ["candle-5"]
  - text: "the white vase"
    targets: ["vase-2"]
  - text: "the middle candle"
    targets: ["candle-3"]
  - text: "a blue vase"
    targets: ["vase-1", "vase-3"]
objects:
  - id: "candle-1"
    category: "candle"
    position: [-0.400, 0.250, 0.060]
    state: "unlit"
  - id: "candle-2"
    category: "candle"
    position: [-0.200, 0.250, 0.060]
    state: "lit"
  - id: "candle-3"
    category: "candle"
    position: [0.000, 0.250, 0.060]
    state: "unlit"
  - id: "candle-4"
    category: "candle"
    position: [0.200, 0.250, 0.060]
    state: "lit"
  - id: "candle-5"
    category: "candle"
    position: [0.400, 0.250, 0.060]
    state: "unlit"
  - id: "vase-1"
    category: "vase"
    position: [-0.250, 0.550, 0.080]
    color: "blue"
  - id: "vase-2"
    category: "vase"
    position: [0.000, 0.550, 0.080]
    color: "white"
  - id: "vase-3"
    category: "vase"
    position: [0.250, 0.550, 0.080]
    color: "blue"
