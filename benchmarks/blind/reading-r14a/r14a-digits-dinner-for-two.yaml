name: r14a-digits-dinner-for-two
batch: "reading-r14a"
style: "digits"
description: >
  Dining table set for 2, one place on the left and one on the right. 2
  dinner plates, each with 1 fork on its left and 1 knife on its right, and
  a couple of napkins folded on the plates. 2 wine glasses at the back of the
  places; only the left one has wine in it, half full of red. Basket with 6
  bread rolls in the middle, and a pair of tall white candles behind it.
requests:
  - text: a bread roll
    targets: [roll-1, roll-2, roll-3, roll-4, roll-5, roll-6]
  - text: the glass with wine in it
    targets: [glass-1]
  - text: a candle
    targets: [candle-1, candle-2]
  - text: the plate on the left
    targets: [plate-1]
  - text: a knife
    targets: [knife-1, knife-2]
  - text: pass me a napkin
    targets: [napkin-1, napkin-2]
  - text: the empty wine glass
    targets: [glass-2]
objects:
  - id: plate-1
    category: plate
    position: [-0.35, 0.18, 0.01]
    kind: dinner
  - id: napkin-1
    category: napkin
    position: [-0.35, 0.18, 0.025]
    rests_on: plate-1
    state: folded
  - id: fork-1
    category: fork
    position: [-0.50, 0.18, 0.005]
  - id: knife-1
    category: knife
    position: [-0.20, 0.18, 0.005]
  - id: glass-1
    category: wine glass
    position: [-0.28, 0.38, 0.09]
    contents: red wine
    state: half full
  - id: plate-2
    category: plate
    position: [0.35, 0.18, 0.01]
    kind: dinner
  - id: napkin-2
    category: napkin
    position: [0.35, 0.18, 0.025]
    rests_on: plate-2
    state: folded
  - id: fork-2
    category: fork
    position: [0.20, 0.18, 0.005]
  - id: knife-2
    category: knife
    position: [0.50, 0.18, 0.005]
  - id: glass-2
    category: wine glass
    position: [0.42, 0.38, 0.09]
    state: empty
  - id: basket-1
    category: basket
    position: [0.0, 0.40, 0.05]
  - id: roll-1
    category: bread roll
    position: [-0.05, 0.37, 0.04]
    in: basket-1
  - id: roll-2
    category: bread roll
    position: [0.0, 0.37, 0.04]
    in: basket-1
  - id: roll-3
    category: bread roll
    position: [0.05, 0.37, 0.04]
    in: basket-1
  - id: roll-4
    category: bread roll
    position: [-0.05, 0.43, 0.04]
    in: basket-1
  - id: roll-5
    category: bread roll
    position: [0.0, 0.43, 0.04]
    in: basket-1
  - id: roll-6
    category: bread roll
    position: [0.05, 0.43, 0.04]
    in: basket-1
  - id: candle-1
    category: candle
    position: [-0.06, 0.60, 0.13]
    color: white
    size: tall
  - id: candle-2
    category: candle
    position: [0.06, 0.60, 0.13]
    color: white
    size: tall
