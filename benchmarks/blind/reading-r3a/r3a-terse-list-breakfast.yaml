name: "r3a-terse-list-breakfast"
style: "terse-list"
batch: "reading-r3a"
description: >
  red mug, two spoons, a plate, butter dish, jar of marmalade, salt shaker.
  mug far left, plate in the middle, spoons to the right of the plate,
  jar behind the plate, salt at the back on the left.
requests:
  - text: "pass me a spoon"
    targets: ["spoon-1", "spoon-2"]
  - text: "the thing behind the plate"
    targets: ["jar-1"]
  - text: "the red mug"
    targets: ["mug-1"]
  - text: "can I have the salt"
    targets: ["shaker-1"]
objects:
  - id: "mug-1"
    category: "mug"
    position: [-0.40, 0.30, 0.05]
    color: "red"
  - id: "plate-1"
    category: "plate"
    position: [0.00, 0.30, 0.01]
  - id: "spoon-1"
    category: "spoon"
    position: [0.18, 0.28, 0.01]
  - id: "spoon-2"
    category: "spoon"
    position: [0.23, 0.28, 0.01]
  - id: "jar-1"
    category: "jar"
    position: [0.00, 0.55, 0.06]
    contents: "marmalade"
  - id: "dish-1"
    category: "butter dish"
    position: [0.30, 0.50, 0.03]
  - id: "shaker-1"
    category: "salt shaker"
    position: [-0.35, 0.72, 0.05]
