name: r12b-rows-grids-candles
batch: "reading-r12b"
style: "rows-grids"
description: >
  Down the middle of the dining table runs a line of six candles, left to
  right: white, white, red, white, red, red. The third one is cracked. In front
  of the candles is a row of four place cards, Anna, Ben, Chloe and Dev, in that
  order from the left. At the far right end there's a vase of tulips.
requests:
  - text: a red candle
    targets: [candle-3, candle-5, candle-6]
  - text: the cracked candle
    targets: [candle-3]
  - text: the last candle on the right
    targets: [candle-6]
  - text: Ben's place card
    targets: [card-2]
  - text: the second white candle from the left
    targets: [candle-2]
  - text: the flowers
    targets: [vase-1]
objects:
  - id: candle-1
    category: candle
    position: [-0.5, 0.5, 0.1]
    color: white
  - id: candle-2
    category: candle
    position: [-0.3, 0.5, 0.1]
    color: white
  - id: candle-3
    category: candle
    position: [-0.1, 0.5, 0.1]
    color: red
    state: cracked
  - id: candle-4
    category: candle
    position: [0.1, 0.5, 0.1]
    color: white
  - id: candle-5
    category: candle
    position: [0.3, 0.5, 0.1]
    color: red
  - id: candle-6
    category: candle
    position: [0.5, 0.5, 0.1]
    color: red
  - id: card-1
    category: place card
    position: [-0.3, 0.3, 0.03]
    name: anna
  - id: card-2
    category: place card
    position: [-0.1, 0.3, 0.03]
    name: ben
  - id: card-3
    category: place card
    position: [0.1, 0.3, 0.03]
    name: chloe
  - id: card-4
    category: place card
    position: [0.3, 0.3, 0.03]
    name: dev
  - id: vase-1
    category: vase
    position: [0.75, 0.5, 0.12]
    contents: tulips
