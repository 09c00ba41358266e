name: r9a-digits-dining
batch: "reading-r9a"
style: "digits"
description: >
  Table set for 4: 4 plates, 4 forks on the left of each plate, 2 candles in the middle, a couple of
  napkin rings and a pair of salt and pepper shakers. 1 bread basket with 3 rolls.
requests:
  - text: a fork
    targets: [fork-1, fork-2, fork-3, fork-4]
  - text: a roll
    targets: [roll-1, roll-2, roll-3]
  - text: the bread basket
    targets: [basket-1]
  - text: a candle
    targets: [candle-1, candle-2]
  - text: the pepper
    targets: [pepper-1]
  - text: a napkin ring
    targets: [ring-1, ring-2]
  - text: the leftmost plate
    targets: [plate-1]
objects:
  - id: plate-1
    category: plate
    position: [-0.60, 0.15, 0.01]
  - id: plate-2
    category: plate
    position: [-0.20, 0.15, 0.01]
  - id: plate-3
    category: plate
    position: [0.20, 0.15, 0.01]
  - id: plate-4
    category: plate
    position: [0.60, 0.15, 0.01]
  - id: fork-1
    category: fork
    position: [-0.75, 0.15, 0.01]
  - id: fork-2
    category: fork
    position: [-0.35, 0.15, 0.01]
  - id: fork-3
    category: fork
    position: [0.05, 0.15, 0.01]
  - id: fork-4
    category: fork
    position: [0.45, 0.15, 0.01]
  - id: candle-1
    category: candle
    position: [-0.08, 0.50, 0.10]
  - id: candle-2
    category: candle
    position: [0.08, 0.50, 0.10]
  - id: ring-1
    category: napkin ring
    position: [-0.20, 0.35, 0.02]
  - id: ring-2
    category: napkin ring
    position: [0.20, 0.35, 0.02]
  - id: salt-1
    category: salt shaker
    position: [-0.05, 0.65, 0.05]
  - id: pepper-1
    category: pepper shaker
    position: [0.05, 0.65, 0.05]
  - id: basket-1
    category: bread basket
    position: [0.40, 0.55, 0.05]
  - id: roll-1
    category: roll
    position: [0.37, 0.55, 0.07]
    in: basket-1
  - id: roll-2
    category: roll
    position: [0.43, 0.55, 0.07]
    in: basket-1
  - id: roll-3
    category: roll
    position: [0.40, 0.58, 0.09]
    in: basket-1
