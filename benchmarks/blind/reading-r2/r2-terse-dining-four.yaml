name: "r2-terse-dining-four"
batch: "reading-r2"
style: "terse-list"
description: "Dining table. 4 place settings in a row along near edge. Each one: plate, fork on the left, knife on the right, wine glass behind knife. Further back in the middle: salt, candle (not lit), pepper, in that order left to right."
requests:
  - text: "a fork"
    targets: ["fork-1", "fork-2", "fork-3", "fork-4"]
  - text: "the wine glass on the far right"
    targets: ["glass-4"]
  - text: "the candle"
    targets: ["candle-1"]
  - text: "something to eat off"
    targets: ["plate-1", "plate-2", "plate-3", "plate-4"]
objects:
  - id: "plate-1"
    category: "plate"
    position: [-0.54, 0.2, 0.01]
  - id: "fork-1"
    category: "fork"
    position: [-0.66, 0.2, 0.005]
  - id: "knife-1"
    category: "knife"
    position: [-0.42, 0.2, 0.005]
  - id: "glass-1"
    category: "wine glass"
    position: [-0.42, 0.33, 0.09]
  - id: "plate-2"
    category: "plate"
    position: [-0.18, 0.2, 0.01]
  - id: "fork-2"
    category: "fork"
    position: [-0.3, 0.2, 0.005]
  - id: "knife-2"
    category: "knife"
    position: [-0.06, 0.2, 0.005]
  - id: "glass-2"
    category: "wine glass"
    position: [-0.06, 0.33, 0.09]
  - id: "plate-3"
    category: "plate"
    position: [0.18, 0.2, 0.01]
  - id: "fork-3"
    category: "fork"
    position: [0.06, 0.2, 0.005]
  - id: "knife-3"
    category: "knife"
    position: [0.3, 0.2, 0.005]
  - id: "glass-3"
    category: "wine glass"
    position: [0.3, 0.33, 0.09]
  - id: "plate-4"
    category: "plate"
    position: [0.54, 0.2, 0.01]
  - id: "fork-4"
    category: "fork"
    position: [0.42, 0.2, 0.005]
  - id: "knife-4"
    category: "knife"
    position: [0.66, 0.2, 0.005]
  - id: "glass-4"
    category: "wine glass"
    position: [0.66, 0.33, 0.09]
  - id: "salt-1"
    category: "shaker"
    position: [-0.1, 0.65, 0.045]
    contents: "salt"
  - id: "candle-1"
    category: "candle"
    position: [0.0, 0.65, 0.1]
    state: "unlit"
  - id: "pepper-1"
    category: "shaker"
    position: [0.1, 0.65, 0.045]
    contents: "pepper"
