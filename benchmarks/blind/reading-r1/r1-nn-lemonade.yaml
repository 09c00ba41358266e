name: r1-nn-lemonade
batch: reading-r1
style: non-native
description: "On garden table we have the flowers in a vase, blue vase, and one jug of lemonade with four glasses around of it. One of glasses, the one on left side of the jug, is already full, the others are empty still. The vase is more far from you than the jug."
requests:
  - text: "an empty glass"
    targets: ["glass-2", "glass-3", "glass-4"]
  - text: "the vase"
    targets: ["vase-1"]
  - text: "something to drink"
    targets: ["jug-1", "glass-1"]
  - text: "the full glass"
    targets: ["glass-1"]
objects:
  - {id: "vase-1", category: "vase", position: [0.0, 0.7, 0.1], color: "blue", contents: "flowers"}
  - {id: "jug-1", category: "jug", position: [0.0, 0.42, 0.08], contents: "lemonade"}
  - {id: "glass-1", category: "glass", position: [-0.13, 0.42, 0.05], state: "full"}
  - {id: "glass-2", category: "glass", position: [0.13, 0.42, 0.05], state: "empty"}
  - {id: "glass-3", category: "glass", position: [0.0, 0.29, 0.05], state: "empty"}
  - {id: "glass-4", category: "glass", position: [0.0, 0.55, 0.05], state: "empty"}
