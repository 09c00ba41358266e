name: "r2-rows-eggs"
batch: "reading-r2"
style: "rows-grids"
description: "Six eggs on the counter in two rows of three. The front row is brown, the back row white. A whisk lies to the right of the eggs and a mixing bowl sits behind them."
requests:
  - text: "a brown egg"
    targets: ["egg-f1", "egg-f2", "egg-f3"]
  - text: "the egg at the back on the left"
    targets: ["egg-b1"]
  - text: "the middle egg in the front row"
    targets: ["egg-f2"]
  - text: "the whisk"
    targets: ["whisk-1"]
objects:
  - id: "egg-f1"
    category: "egg"
    position: [-0.06, 0.3, 0.025]
    color: "brown"
  - id: "egg-f2"
    category: "egg"
    position: [0.0, 0.3, 0.025]
    color: "brown"
  - id: "egg-f3"
    category: "egg"
    position: [0.06, 0.3, 0.025]
    color: "brown"
  - id: "egg-b1"
    category: "egg"
    position: [-0.06, 0.38, 0.025]
    color: "white"
  - id: "egg-b2"
    category: "egg"
    position: [0.0, 0.38, 0.025]
    color: "white"
  - id: "egg-b3"
    category: "egg"
    position: [0.06, 0.38, 0.025]
    color: "white"
  - id: "whisk-1"
    category: "whisk"
    position: [0.22, 0.34, 0.02]
  - id: "bowl-1"
    category: "mixing bowl"
    position: [0.0, 0.62, 0.06]
