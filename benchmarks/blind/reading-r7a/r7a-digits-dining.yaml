name: r7a-digits-dining
batch: "reading-r7a"
style: "digits"
description: >
  Table's set for 4: 4 plates, 4 forks, 4 wine glasses, a pair of silver candlesticks in the middle and 1 salt cellar.
  2 of the plates are the good china with the gold rim, the other 2 are plain white ones from Ikea.
requests:
  - text: a plate with the gold rim
    targets: [plate-1, plate-2]
  - text: one of the plain white plates
    targets: [plate-3, plate-4]
  - text: pass me a candlestick
    targets: [candlestick-1, candlestick-2]
  - text: I need a fork
    targets: [fork-1, fork-2, fork-3, fork-4]
  - text: salt please
    targets: [salt-1]
  - text: a glass
    targets: [glass-1, glass-2, glass-3, glass-4]
objects:
  - id: plate-1
    category: plate
    material: china
    rim: gold
    position: [-0.30, 0.12, 0.01]
  - id: plate-2
    category: plate
    material: china
    rim: gold
    position: [0.30, 0.12, 0.01]
  - id: plate-3
    category: plate
    color: white
    pattern: plain
    brand: ikea
    position: [-0.30, 0.68, 0.01]
  - id: plate-4
    category: plate
    color: white
    pattern: plain
    brand: ikea
    position: [0.30, 0.68, 0.01]
  - id: fork-1
    category: fork
    position: [-0.45, 0.12, 0.01]
  - id: fork-2
    category: fork
    position: [0.15, 0.12, 0.01]
  - id: fork-3
    category: fork
    position: [-0.15, 0.68, 0.01]
  - id: fork-4
    category: fork
    position: [0.45, 0.68, 0.01]
  - id: glass-1
    category: wine glass
    position: [-0.18, 0.25, 0.10]
  - id: glass-2
    category: wine glass
    position: [0.42, 0.25, 0.10]
  - id: glass-3
    category: wine glass
    position: [-0.42, 0.55, 0.10]
  - id: glass-4
    category: wine glass
    position: [0.18, 0.55, 0.10]
  - id: candlestick-1
    category: candlestick
    material: silver
    position: [-0.08, 0.40, 0.12]
  - id: candlestick-2
    category: candlestick
    material: silver
    position: [0.08, 0.40, 0.12]
  - id: salt-1
    category: salt cellar
    position: [0.00, 0.30, 0.03]
