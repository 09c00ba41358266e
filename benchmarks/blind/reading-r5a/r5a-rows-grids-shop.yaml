name: r5a-rows-grids-shop
batch: "reading-r5a"
style: "rows-grids"
description: >
  On the gift shop counter the candles are set out in two rows. Back row: four
  tall pillar candles, from left to right white, white, red, green. Front row:
  four little jar candles, lavender, lavender, vanilla, pine, and the second
  one of those has a cracked lid. A pen is lying at the far right end.
requests:
  - text: a white candle
    targets: [candle-b1, candle-b2]
  - text: the red candle
    targets: [candle-b3]
  - text: one of the lavender candles
    targets: [candle-f1, candle-f2]
  - text: the one with the cracked lid
    targets: [candle-f2]
  - text: the third candle from the left in the front row
    targets: [candle-f3]
  - text: a tall candle
    targets: [candle-b1, candle-b2, candle-b3, candle-b4]
objects:
  - {id: candle-b1, category: candle, position: [-0.30, 0.45, 0.10], kind: pillar, size: 2, color: white}
  - {id: candle-b2, category: candle, position: [-0.15, 0.45, 0.10], kind: pillar, size: 2, color: white}
  - {id: candle-b3, category: candle, position: [0.00, 0.45, 0.10], kind: pillar, size: 2, color: red}
  - {id: candle-b4, category: candle, position: [0.15, 0.45, 0.10], kind: pillar, size: 2, color: green}
  - {id: candle-f1, category: candle, position: [-0.30, 0.25, 0.04], kind: jar, size: 1, scent: lavender}
  - {id: candle-f2, category: candle, position: [-0.15, 0.25, 0.04], kind: jar, size: 1, scent: lavender, lid: cracked}
  - {id: candle-f3, category: candle, position: [0.00, 0.25, 0.04], kind: jar, size: 1, scent: vanilla}
  - {id: candle-f4, category: candle, position: [0.15, 0.25, 0.04], kind: jar, size: 1, scent: pine}
  - {id: pen-1, category: pen, position: [0.55, 0.30, 0.005]}
