name: r6b-rows-grids-gift-shop
batch: "reading-r6b"
style: "rows-grids"
description: >
  At the front of the gift shop counter there's a row of six pillar candles, left
  to right: red, red, blue, white, white, blue. The third one is chipped. Behind
  them stands a second row of four little jar candles, all cream, and the last
  one on the right has lost its lid. The card machine is at the far right end.
requests:
  - text: a red candle
    targets: [pillar-1, pillar-2]
  - text: the chipped one
    targets: [pillar-3]
  - text: the blue candle at the end of the front row
    targets: [pillar-6]
  - text: the jar candle without a lid
    targets: [jar-4]
  - text: a blue candle
    targets: [pillar-3, pillar-6]
  - text: a green candle
    targets: []
objects:
  - id: pillar-1
    category: candle
    position: [-0.35, 0.12, 0.08]
    kind: pillar
    color: red
  - id: pillar-2
    category: candle
    position: [-0.25, 0.12, 0.08]
    kind: pillar
    color: red
  - id: pillar-3
    category: candle
    position: [-0.15, 0.12, 0.08]
    kind: pillar
    color: blue
    state: chipped
  - id: pillar-4
    category: candle
    position: [-0.05, 0.12, 0.08]
    kind: pillar
    color: white
  - id: pillar-5
    category: candle
    position: [0.05, 0.12, 0.08]
    kind: pillar
    color: white
  - id: pillar-6
    category: candle
    position: [0.15, 0.12, 0.08]
    kind: pillar
    color: blue
  - id: jar-1
    category: candle
    position: [-0.30, 0.30, 0.05]
    kind: jar
    color: cream
  - id: jar-2
    category: candle
    position: [-0.18, 0.30, 0.05]
    kind: jar
    color: cream
  - id: jar-3
    category: candle
    position: [-0.06, 0.30, 0.05]
    kind: jar
    color: cream
  - id: jar-4
    category: candle
    position: [0.06, 0.30, 0.05]
    kind: jar
    color: cream
    state: no lid
  - id: reader-1
    category: card machine
    position: [0.50, 0.25, 0.03]
