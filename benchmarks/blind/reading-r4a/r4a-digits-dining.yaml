name: r4a-digits-dining
batch: "reading-r4a"
style: "digits"
description: >
  Table set for 4 but only 3 places done so far: 3 dinner plates in a line
  along the front, a fork to the left of each, 2 knives (the right-hand place
  is missing its knife), and a couple of red napkins. A pair of brass
  candlesticks in the middle, each with a white candle in it. 1 water jug, half
  full, on the right, and 6 glasses along the back, 2 of which are the tall
  ones, the first 2 on the left.
requests:
  - text: "a fork"
    targets: [fork-1, fork-2, fork-3]
  - text: "one of the tall glasses"
    targets: [glass-1, glass-2]
  - text: "a red napkin"
    targets: [napkin-1, napkin-2]
  - text: "the jug"
    targets: [jug-1]
  - text: "a candle"
    targets: [candle-1, candle-2]
  - text: "any glass"
    targets: [glass-1, glass-2, glass-3, glass-4, glass-5, glass-6]
  - text: "a soup spoon"
    targets: []
objects:
  - id: plate-1
    category: plate
    position: [-0.4, 0.25, 0.01]
    kind: dinner
  - id: plate-2
    category: plate
    position: [0.0, 0.25, 0.01]
    kind: dinner
  - id: plate-3
    category: plate
    position: [0.4, 0.25, 0.01]
    kind: dinner
  - id: fork-1
    category: fork
    position: [-0.54, 0.25, 0.005]
  - id: fork-2
    category: fork
    position: [-0.14, 0.25, 0.005]
  - id: fork-3
    category: fork
    position: [0.26, 0.25, 0.005]
  - id: knife-1
    category: knife
    position: [-0.26, 0.25, 0.005]
  - id: knife-2
    category: knife
    position: [0.14, 0.25, 0.005]
  - id: napkin-1
    category: napkin
    position: [-0.4, 0.1, 0.005]
    color: red
  - id: napkin-2
    category: napkin
    position: [0.0, 0.1, 0.005]
    color: red
  - id: candlestick-1
    category: candlestick
    position: [-0.1, 0.5, 0.1]
    material: brass
  - id: candlestick-2
    category: candlestick
    position: [0.1, 0.5, 0.1]
    material: brass
  - id: candle-1
    category: candle
    position: [-0.1, 0.5, 0.25]
    in: candlestick-1
    color: white
  - id: candle-2
    category: candle
    position: [0.1, 0.5, 0.25]
    in: candlestick-2
    color: white
  - id: jug-1
    category: jug
    position: [0.5, 0.5, 0.1]
    contents: water
    state: half full
  - id: glass-1
    category: glass
    position: [-0.5, 0.72, 0.08]
    size: 2
  - id: glass-2
    category: glass
    position: [-0.38, 0.72, 0.08]
    size: 2
  - id: glass-3
    category: glass
    position: [-0.26, 0.72, 0.06]
    size: 1
  - id: glass-4
    category: glass
    position: [-0.14, 0.72, 0.06]
    size: 1
  - id: glass-5
    category: glass
    position: [-0.02, 0.72, 0.06]
    size: 1
  - id: glass-6
    category: glass
    position: [0.1, 0.72, 0.06]
    size: 1
