name: r6a-digits-dinner-party
batch: "reading-r6a"
style: "digits"
description: >
  Dinner table set for 4, 2 places on each side. 4 plates: the 2 white ones on my side, the 2 blue
  ones across. Each place has 1 fork, 1 knife and 1 glass. 2 tall candles in the middle, a jug of
  water and 1 bottle of red.
requests:
  - text: "a blue plate"
    targets: [plate-3, plate-4]
  - text: "the white plate on the right"
    targets: [plate-2]
  - text: "a candle"
    targets: [candle-1, candle-2]
  - text: "the wine"
    targets: [bottle-1]
  - text: "the water jug"
    targets: [jug-1]
  - text: "a knife"
    targets: [knife-1, knife-2, knife-3, knife-4]
objects:
  - id: plate-1
    category: plate
    position: [-0.3, 0.15, 0.01]
    color: white
  - id: plate-2
    category: plate
    position: [0.3, 0.15, 0.01]
    color: white
  - id: plate-3
    category: plate
    position: [-0.3, 0.85, 0.01]
    color: blue
  - id: plate-4
    category: plate
    position: [0.3, 0.85, 0.01]
    color: blue
  - id: fork-1
    category: fork
    position: [-0.45, 0.15, 0.005]
  - id: fork-2
    category: fork
    position: [0.15, 0.15, 0.005]
  - id: fork-3
    category: fork
    position: [-0.15, 0.85, 0.005]
  - id: fork-4
    category: fork
    position: [0.45, 0.85, 0.005]
  - id: knife-1
    category: knife
    position: [-0.15, 0.15, 0.005]
  - id: knife-2
    category: knife
    position: [0.45, 0.15, 0.005]
  - id: knife-3
    category: knife
    position: [-0.45, 0.85, 0.005]
  - id: knife-4
    category: knife
    position: [0.15, 0.85, 0.005]
  - id: glass-1
    category: glass
    position: [-0.2, 0.3, 0.07]
  - id: glass-2
    category: glass
    position: [0.4, 0.3, 0.07]
  - id: glass-3
    category: glass
    position: [-0.4, 0.7, 0.07]
  - id: glass-4
    category: glass
    position: [0.2, 0.7, 0.07]
  - id: candle-1
    category: candle
    position: [-0.1, 0.5, 0.15]
    size: tall
  - id: candle-2
    category: candle
    position: [0.1, 0.5, 0.15]
    size: tall
  - id: jug-1
    category: jug
    position: [0.0, 0.38, 0.1]
    contents: water
  - id: bottle-1
    category: bottle
    position: [0.0, 0.62, 0.15]
    contents: red wine
