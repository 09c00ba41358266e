name: r1-grid-candles
batch: reading-r1
style: rows-grids
description: "A row of five candles runs along the middle of the dining table; the second and fourth are lit, the rest are not. In front of the row, two plates, and a matchbox at the right end of the row."
requests:
  - text: "a lit candle"
    targets: ["candle-2", "candle-4"]
  - text: "an unlit candle"
    targets: ["candle-1", "candle-3", "candle-5"]
  - text: "the middle candle"
    targets: ["candle-3"]
  - text: "the matches"
    targets: ["matchbox-1"]
objects:
  - {id: "candle-1", category: "candle", position: [-0.2, 0.5, 0.08], state: "unlit"}
  - {id: "candle-2", category: "candle", position: [-0.1, 0.5, 0.08], state: "lit"}
  - {id: "candle-3", category: "candle", position: [0.0, 0.5, 0.08], state: "unlit"}
  - {id: "candle-4", category: "candle", position: [0.1, 0.5, 0.08], state: "lit"}
  - {id: "candle-5", category: "candle", position: [0.2, 0.5, 0.08], state: "unlit"}
  - {id: "plate-1", category: "plate", position: [-0.15, 0.28, 0.01]}
  - {id: "plate-2", category: "plate", position: [0.15, 0.28, 0.01]}
  - {id: "matchbox-1", category: "matchbox", position: [0.32, 0.5, 0.01]}
