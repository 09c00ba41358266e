name: "r2-digits-after-dinner"
batch: "reading-r2"
style: "digits"
description: "Dining table after dinner. Six wine glasses in a line along the middle - the first 2 from the left still have red wine in them, the other four are empty. A pair of candles behind them, unlit. 3 dessert bowls stacked one on top of another at the right end. One corkscrew. A couple of bottles of wine near the front, the left one empty, the other half full."
requests:
  - text: "a glass that still has wine in it"
    targets: ["glass-1", "glass-2"]
  - text: "the top bowl"
    targets: ["bowl-3"]
  - text: "a candle"
    targets: ["candle-1", "candle-2"]
  - text: "the empty bottle"
    targets: ["bottle-1"]
objects:
  - id: "glass-1"
    category: "wine glass"
    position: [-0.4, 0.45, 0.09]
    contents: "red wine"
  - id: "glass-2"
    category: "wine glass"
    position: [-0.28, 0.45, 0.09]
    contents: "red wine"
  - id: "glass-3"
    category: "wine glass"
    position: [-0.16, 0.45, 0.09]
    state: "empty"
  - id: "glass-4"
    category: "wine glass"
    position: [-0.04, 0.45, 0.09]
    state: "empty"
  - id: "glass-5"
    category: "wine glass"
    position: [0.08, 0.45, 0.09]
    state: "empty"
  - id: "glass-6"
    category: "wine glass"
    position: [0.2, 0.45, 0.09]
    state: "empty"
  - id: "candle-1"
    category: "candle"
    position: [-0.15, 0.7, 0.1]
    state: "unlit"
  - id: "candle-2"
    category: "candle"
    position: [0.05, 0.7, 0.1]
    state: "unlit"
  - id: "bowl-1"
    category: "bowl"
    position: [0.5, 0.45, 0.02]
    kind: "dessert"
  - id: "bowl-2"
    category: "bowl"
    position: [0.5, 0.45, 0.06]
    rests_on: "bowl-1"
    kind: "dessert"
  - id: "bowl-3"
    category: "bowl"
    position: [0.5, 0.45, 0.1]
    rests_on: "bowl-2"
    kind: "dessert"
  - id: "corkscrew-1"
    category: "corkscrew"
    position: [0.3, 0.2, 0.01]
  - id: "bottle-1"
    category: "bottle"
    position: [-0.2, 0.22, 0.15]
    contents: "wine"
    state: "empty"
  - id: "bottle-2"
    category: "bottle"
    position: [-0.05, 0.22, 0.15]
    contents: "wine"
    state: "half full"
