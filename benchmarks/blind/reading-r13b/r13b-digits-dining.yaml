name: r13b-digits-dining
batch: "reading-r13b"
style: "digits"
description: >
  Table's laid for 4, 2 places on our side and 2 on the far side. That's 4 plates,
  each with 1 fork to its left as you look at it from here. A pair of candles in a
  pair of brass holders in the middle, 1 bottle of water next to them, and 6
  glasses: 4 tumblers for water, one by each plate, and a couple of wine glasses at
  the right-hand end.
requests:
  - text: a plate
    targets: [plate-1, plate-2, plate-3, plate-4]
  - text: the plate nearest me on the left
    targets: [plate-1]
  - text: a wine glass
    targets: [wglass-1, wglass-2]
  - text: a candle
    targets: [candle-1, candle-2]
  - text: the water
    targets: [bottle-1]
  - text: a fork
    targets: [fork-1, fork-2, fork-3, fork-4]
  - text: one of the water glasses
    targets: [tumbler-1, tumbler-2, tumbler-3, tumbler-4]
objects:
  - id: plate-1
    category: plate
    position: [-0.30, 0.15, 0.01]
  - id: plate-2
    category: plate
    position: [0.30, 0.15, 0.01]
  - id: plate-3
    category: plate
    position: [-0.30, 0.75, 0.01]
  - id: plate-4
    category: plate
    position: [0.30, 0.75, 0.01]
  - id: fork-1
    category: fork
    position: [-0.46, 0.15, 0.01]
  - id: fork-2
    category: fork
    position: [0.14, 0.15, 0.01]
  - id: fork-3
    category: fork
    position: [-0.46, 0.75, 0.01]
  - id: fork-4
    category: fork
    position: [0.14, 0.75, 0.01]
  - id: holder-1
    category: candle holder
    position: [-0.06, 0.45, 0.03]
    material: brass
  - id: holder-2
    category: candle holder
    position: [0.06, 0.45, 0.03]
    material: brass
  - id: candle-1
    category: candle
    position: [-0.06, 0.45, 0.14]
    in: holder-1
  - id: candle-2
    category: candle
    position: [0.06, 0.45, 0.14]
    in: holder-2
  - id: bottle-1
    category: bottle
    position: [0.20, 0.45, 0.14]
    contents: water
  - id: tumbler-1
    category: tumbler
    position: [-0.18, 0.28, 0.05]
  - id: tumbler-2
    category: tumbler
    position: [0.42, 0.28, 0.05]
  - id: tumbler-3
    category: tumbler
    position: [-0.18, 0.62, 0.05]
  - id: tumbler-4
    category: tumbler
    position: [0.42, 0.62, 0.05]
  - id: wglass-1
    category: wine glass
    position: [0.65, 0.40, 0.09]
  - id: wglass-2
    category: wine glass
    position: [0.65, 0.50, 0.09]
