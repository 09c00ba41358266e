name: "r3a-non-native-tea"
style: "non-native"
batch: "reading-r3a"
description: >
  On the table there is two cups of tea, one is for me and one is for my
  husband, his cup is the blue one. Also there is one plate with three biscuits
  on top of it, and the sugar bowl with a small spoon inside. The teapot is
  stand behind of everything, in the middle. My cup is near to the teapot at
  left side, my husband cup is in front at right side.
requests:
  - text: "please give me my husband's cup"
    targets: ["cup-2"]
  - text: "one biscuit"
    targets: ["biscuit-1", "biscuit-2", "biscuit-3"]
  - text: "the small spoon"
    targets: ["spoon-1"]
  - text: "the plate"
    targets: ["plate-1"]
  - text: "the cup which is not blue"
    targets: ["cup-1"]
objects:
  - id: "cup-1"
    category: "cup"
    position: [-0.20, 0.55, 0.05]
    contents: "tea"
  - id: "cup-2"
    category: "cup"
    position: [0.25, 0.25, 0.05]
    contents: "tea"
    color: "blue"
  - id: "plate-1"
    category: "plate"
    position: [0.00, 0.25, 0.01]
  - id: "biscuit-1"
    category: "biscuit"
    position: [-0.04, 0.24, 0.025]
    rests_on: "plate-1"
  - id: "biscuit-2"
    category: "biscuit"
    position: [0.04, 0.24, 0.025]
    rests_on: "plate-1"
  - id: "biscuit-3"
    category: "biscuit"
    position: [0.00, 0.28, 0.025]
    rests_on: "plate-1"
  - id: "bowl-1"
    category: "sugar bowl"
    position: [0.30, 0.50, 0.04]
  - id: "spoon-1"
    category: "spoon"
    position: [0.30, 0.50, 0.05]
    in: "bowl-1"
  - id: "teapot-1"
    category: "teapot"
    position: [0.00, 0.72, 0.10]
