name: r11a-rows-grids-dining
batch: "reading-r11a"
style: "rows-grids"
description: >
  Down the middle of the dining table there's a line of six candles. From left to right
  they go white, white, red, white, red, red, and the fourth one has burned down much
  further than the rest. Behind the candles is a row of four wine glasses; the second
  one from the right has a crack in its stem. In front of the candles I've put three
  place cards, which read Anna, Ben and Chloe from left to right.
requests:
  - text: "the third candle from the left"
    targets: [candle-3]
  - text: "a red candle"
    targets: [candle-3, candle-5, candle-6]
  - text: "the cracked glass"
    targets: [glass-3]
  - text: "a white candle"
    targets: [candle-1, candle-2, candle-4]
  - text: "Ben's place card"
    targets: [card-2]
  - text: "the rightmost wine glass"
    targets: [glass-4]
  - text: "the candle that's burned down"
    targets: [candle-4]
objects:
  - id: candle-1
    category: candle
    position: [-0.5, 0.4, 0.08]
    color: white
  - id: candle-2
    category: candle
    position: [-0.3, 0.4, 0.08]
    color: white
  - id: candle-3
    category: candle
    position: [-0.1, 0.4, 0.08]
    color: red
  - id: candle-4
    category: candle
    position: [0.1, 0.4, 0.03]
    color: white
    state: burned down
  - id: candle-5
    category: candle
    position: [0.3, 0.4, 0.08]
    color: red
  - id: candle-6
    category: candle
    position: [0.5, 0.4, 0.08]
    color: red
  - id: glass-1
    category: wine glass
    position: [-0.3, 0.62, 0.1]
  - id: glass-2
    category: wine glass
    position: [-0.1, 0.62, 0.1]
  - id: glass-3
    category: wine glass
    position: [0.1, 0.62, 0.1]
    state: cracked
  - id: glass-4
    category: wine glass
    position: [0.3, 0.62, 0.1]
  - id: card-1
    category: place card
    position: [-0.3, 0.2, 0.03]
    name: anna
  - id: card-2
    category: place card
    position: [0.0, 0.2, 0.03]
    name: ben
  - id: card-3
    category: place card
    position: [0.3, 0.2, 0.03]
    name: chloe
