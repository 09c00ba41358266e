name: r1-terse-two-mugs
batch: reading-r1
style: terse-list
description: "2 mugs, red + blue. Spoon between them. Sugar jar behind the red one."
requests:
  - text: "the red mug"
    targets: ["mug-red"]
  - text: "grab me one of the mugs"
    targets: ["mug-red", "mug-blue"]
  - text: "something to stir my tea with"
    targets: ["spoon-1"]
  - text: "pass the sugar"
    targets: ["jar-sugar"]
objects:
  - {id: "mug-red", category: "mug", position: [-0.1, 0.35, 0.05], color: "red"}
  - {id: "mug-blue", category: "mug", position: [0.1, 0.35, 0.05], color: "blue"}
  - {id: "spoon-1", category: "spoon", position: [0.0, 0.35, 0.01]}
  - {id: "jar-sugar", category: "jar", position: [-0.1, 0.5, 0.06], contents: "sugar"}
