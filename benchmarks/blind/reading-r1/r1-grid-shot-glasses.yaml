name: r1-grid-shot-glasses
batch: reading-r1
style: rows-grids
description: "Sixteen shot glasses in a four-by-four grid on the bar table. The front two rows are filled with water, the back two rows are empty. The glasses in the leftmost column are blue; the others are clear."
requests:
  - text: "an empty blue glass"
    targets: ["glass-r3c1", "glass-r4c1"]
  - text: "the glass in the front right corner"
    targets: ["glass-r1c4"]
  - text: "a full glass"
    targets: ["glass-r1c1", "glass-r1c2", "glass-r1c3", "glass-r1c4", "glass-r2c1", "glass-r2c2", "glass-r2c3", "glass-r2c4"]
  - text: "a red glass"
    targets: []
objects:
  - {id: "glass-r1c1", category: "shot glass", position: [-0.09, 0.25, 0.03], color: "blue", state: "full", contents: "water"}
  - {id: "glass-r1c2", category: "shot glass", position: [-0.03, 0.25, 0.03], color: "clear", state: "full", contents: "water"}
  - {id: "glass-r1c3", category: "shot glass", position: [0.03, 0.25, 0.03], color: "clear", state: "full", contents: "water"}
  - {id: "glass-r1c4", category: "shot glass", position: [0.09, 0.25, 0.03], color: "clear", state: "full", contents: "water"}
  - {id: "glass-r2c1", category: "shot glass", position: [-0.09, 0.31, 0.03], color: "blue", state: "full", contents: "water"}
  - {id: "glass-r2c2", category: "shot glass", position: [-0.03, 0.31, 0.03], color: "clear", state: "full", contents: "water"}
  - {id: "glass-r2c3", category: "shot glass", position: [0.03, 0.31, 0.03], color: "clear", state: "full", contents: "water"}
  - {id: "glass-r2c4", category: "shot glass", position: [0.09, 0.31, 0.03], color: "clear", state: "full", contents: "water"}
  - {id: "glass-r3c1", category: "shot glass", position: [-0.09, 0.37, 0.03], color: "blue", state: "empty"}
  - {id: "glass-r3c2", category: "shot glass", position: [-0.03, 0.37, 0.03], color: "clear", state: "empty"}
  - {id: "glass-r3c3", category: "shot glass", position: [0.03, 0.37, 0.03], color: "clear", state: "empty"}
  - {id: "glass-r3c4", category: "shot glass", position: [0.09, 0.37, 0.03], color: "clear", state: "empty"}
  - {id: "glass-r4c1", category: "shot glass", position: [-0.09, 0.43, 0.03], color: "blue", state: "empty"}
  - {id: "glass-r4c2", category: "shot glass", position: [-0.03, 0.43, 0.03], color: "clear", state: "empty"}
  - {id: "glass-r4c3", category: "shot glass", position: [0.03, 0.43, 0.03], color: "clear", state: "empty"}
  - {id: "glass-r4c4", category: "shot glass", position: [0.09, 0.43, 0.03], color: "clear", state: "empty"}
