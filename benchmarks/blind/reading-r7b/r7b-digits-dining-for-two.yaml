name: r7b-digits-dining-for-two
batch: "reading-r7b"
style: "digits"
description: >
  Dining table laid for 2. Each place has 1 plate with a fork on the left and
  a knife on the right. In the middle: a jug of water, a couple of candles and
  a bowl with 5 tangerines. 3 glasses, 1 of them a wine glass, standing at the
  back.
requests:
  - text: a plate
    targets: [plate-1, plate-2]
  - text: the wine glass
    targets: [wine-glass-1]
  - text: a glass
    targets: [glass-1, glass-2, wine-glass-1]
  - text: a tangerine
    targets: [tangerine-1, tangerine-2, tangerine-3, tangerine-4, tangerine-5]
  - text: the jug
    targets: [jug-1]
  - text: a candle
    targets: [candle-1, candle-2]
  - text: the knife from the left-hand place setting
    targets: [knife-1]
objects:
  - id: plate-1
    category: plate
    position: [-0.35, 0.20, 0.01]
  - id: fork-1
    category: fork
    position: [-0.50, 0.20, 0.005]
  - id: knife-1
    category: knife
    position: [-0.20, 0.20, 0.005]
  - id: plate-2
    category: plate
    position: [0.35, 0.20, 0.01]
  - id: fork-2
    category: fork
    position: [0.20, 0.20, 0.005]
  - id: knife-2
    category: knife
    position: [0.50, 0.20, 0.005]
  - id: jug-1
    category: jug
    position: [-0.10, 0.45, 0.10]
    contents: water
  - id: candle-1
    category: candle
    position: [0.0, 0.50, 0.10]
  - id: candle-2
    category: candle
    position: [0.05, 0.50, 0.10]
  - id: bowl-1
    category: bowl
    position: [0.15, 0.45, 0.04]
  - id: tangerine-1
    category: tangerine
    position: [0.162, 0.488, 0.05]
    in: bowl-1
  - id: tangerine-2
    category: tangerine
    position: [0.118, 0.474, 0.05]
    in: bowl-1
  - id: tangerine-3
    category: tangerine
    position: [0.118, 0.426, 0.05]
    in: bowl-1
  - id: tangerine-4
    category: tangerine
    position: [0.162, 0.412, 0.05]
    in: bowl-1
  - id: tangerine-5
    category: tangerine
    position: [0.190, 0.450, 0.05]
    in: bowl-1
  - id: glass-1
    category: glass
    position: [-0.20, 0.70, 0.06]
  - id: glass-2
    category: glass
    position: [0.0, 0.70, 0.06]
  - id: wine-glass-1
    category: wine glass
    position: [0.20, 0.70, 0.09]
