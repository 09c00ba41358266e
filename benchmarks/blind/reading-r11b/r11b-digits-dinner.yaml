name: r11b-digits-dinner
batch: "reading-r11b"
style: "digits"
description: >
  Table for 2 tonight. 2 plates, one at each end, with 1 fork to the left of each and 1 knife
  to the right. 2 wine glasses, a pair of white candles in the middle, and 1 bottle of red
  already open. A vase with 3 tulips, 1 yellow and 2 red. A couple of spare napkins at the
  corner.
requests:
  - text: a fork
    targets: [fork-1, fork-2]
  - text: pass me a tulip
    targets: [tulip-1, tulip-2, tulip-3]
  - text: one of the red tulips
    targets: [tulip-2, tulip-3]
  - text: the wine
    targets: [bottle-1]
  - text: a candle
    targets: [candle-1, candle-2]
  - text: a napkin
    targets: [napkin-1, napkin-2]
  - text: bring me the vase
    targets: [vase-1]
objects:
  - {id: plate-1, category: plate, position: [-0.6, 0.4, 0.01]}
  - {id: plate-2, category: plate, position: [0.6, 0.4, 0.01]}
  - {id: fork-1, category: fork, position: [-0.6, 0.55, 0.005]}
  - {id: knife-1, category: knife, position: [-0.6, 0.25, 0.005]}
  - {id: fork-2, category: fork, position: [0.6, 0.25, 0.005]}
  - {id: knife-2, category: knife, position: [0.6, 0.55, 0.005]}
  - {id: glass-1, category: wine glass, position: [-0.45, 0.55, 0.1]}
  - {id: glass-2, category: wine glass, position: [0.45, 0.25, 0.1]}
  - {id: candle-1, category: candle, position: [-0.05, 0.4, 0.12], color: white}
  - {id: candle-2, category: candle, position: [0.05, 0.4, 0.12], color: white}
  - {id: bottle-1, category: bottle, position: [0.0, 0.55, 0.15], contents: red wine, state: open}
  - {id: vase-1, category: vase, position: [0.0, 0.25, 0.1]}
  - {id: tulip-1, category: tulip, position: [0.0, 0.25, 0.25], in: vase-1, color: yellow}
  - {id: tulip-2, category: tulip, position: [-0.02, 0.25, 0.25], in: vase-1, color: red}
  - {id: tulip-3, category: tulip, position: [0.02, 0.25, 0.25], in: vase-1, color: red}
  - {id: napkin-1, category: napkin, position: [0.7, 0.7, 0.005], state: spare}
  - {id: napkin-2, category: napkin, position: [0.7, 0.6, 0.005], state: spare}
