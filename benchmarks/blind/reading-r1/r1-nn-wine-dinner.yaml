name: r1-nn-wine-dinner
batch: reading-r1
style: non-native
description: "For the dinner I have prepared: four glass of wine, two of red and two of white, they stand in one line before of the plates, the red ones on the left. The plates are two, big and white. Between of the plates is a candle which is burning."
requests:
  - text: "a glass of red wine"
    targets: ["glass-1", "glass-2"]
  - text: "the candle"
    targets: ["candle-1"]
  - text: "a plate"
    targets: ["plate-1", "plate-2"]
  - text: "a glass of white wine"
    targets: ["glass-3", "glass-4"]
objects:
  - {id: "glass-1", category: "glass", position: [-0.18, 0.3, 0.07], contents: "red wine"}
  - {id: "glass-2", category: "glass", position: [-0.06, 0.3, 0.07], contents: "red wine"}
  - {id: "glass-3", category: "glass", position: [0.06, 0.3, 0.07], contents: "white wine"}
  - {id: "glass-4", category: "glass", position: [0.18, 0.3, 0.07], contents: "white wine"}
  - {id: "plate-1", category: "plate", position: [-0.2, 0.52, 0.01], color: "white"}
  - {id: "plate-2", category: "plate", position: [0.2, 0.52, 0.01], color: "white"}
  - {id: "candle-1", category: "candle", position: [0.0, 0.52, 0.06], state: "lit"}
