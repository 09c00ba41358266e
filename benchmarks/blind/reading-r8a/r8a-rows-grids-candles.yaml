name: r8a-rows-grids-candles
batch: "reading-r8a"
style: "rows-grids"
description: >
  For the dinner party I've set a line of seven candles down the middle of the dining table. From
  left to right they go white, white, red, white, red, red, white. The third one is a bit shorter
  than the others because it's been lit before. In front of the candles there are three silver
  napkin rings in a row, and a box of matches sits at the right end of the line.
requests:
  - text: the third candle from the left
    targets: [candle-3]
  - text: a red candle
    targets: [candle-3, candle-5, candle-6]
  - text: the shortest candle
    targets: [candle-3]
  - text: the last white candle on the right
    targets: [candle-7]
  - text: a white candle
    targets: [candle-1, candle-2, candle-4, candle-7]
  - text: one of the napkin rings
    targets: [napkin-ring-1, napkin-ring-2, napkin-ring-3]
  - text: the matches
    targets: [box-1]
objects:
  - {id: candle-1, category: candle, position: [-0.36, 0.45, 0.10], color: white, size: 2}
  - {id: candle-2, category: candle, position: [-0.24, 0.45, 0.10], color: white, size: 2}
  - {id: candle-3, category: candle, position: [-0.12, 0.45, 0.08], color: red, size: 1, state: lit before}
  - {id: candle-4, category: candle, position: [0.00, 0.45, 0.10], color: white, size: 2}
  - {id: candle-5, category: candle, position: [0.12, 0.45, 0.10], color: red, size: 2}
  - {id: candle-6, category: candle, position: [0.24, 0.45, 0.10], color: red, size: 2}
  - {id: candle-7, category: candle, position: [0.36, 0.45, 0.10], color: white, size: 2}
  - {id: napkin-ring-1, category: napkin ring, position: [-0.12, 0.30, 0.02], color: silver}
  - {id: napkin-ring-2, category: napkin ring, position: [0.00, 0.30, 0.02], color: silver}
  - {id: napkin-ring-3, category: napkin ring, position: [0.12, 0.30, 0.02], color: silver}
  - {id: box-1, category: box, position: [0.48, 0.45, 0.01], contents: matches}
