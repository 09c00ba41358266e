name: "r2-terse-lemons-bowl"
batch: "reading-r2"
style: "terse-list"
description: "Kitchen counter. bowl in the middle, 3 lemons + a lime in it. knife right of bowl. cutting board in front of the bowl. salt shaker back left."
requests:
  - text: "grab me a lemon"
    targets: ["lemon-1", "lemon-2", "lemon-3"]
  - text: "the lime please"
    targets: ["lime-1"]
  - text: "something sour"
    targets: ["lemon-1", "lemon-2", "lemon-3", "lime-1"]
  - text: "pass me a fork"
    targets: []
objects:
  - id: "bowl-1"
    category: "bowl"
    position: [0.0, 0.45, 0.04]
  - id: "lemon-1"
    category: "lemon"
    position: [-0.035, 0.46, 0.05]
    in: "bowl-1"
  - id: "lemon-2"
    category: "lemon"
    position: [0.035, 0.46, 0.05]
    in: "bowl-1"
  - id: "lemon-3"
    category: "lemon"
    position: [0.0, 0.415, 0.05]
    in: "bowl-1"
  - id: "lime-1"
    category: "lime"
    position: [0.0, 0.49, 0.05]
    in: "bowl-1"
  - id: "knife-1"
    category: "knife"
    position: [0.2, 0.45, 0.01]
  - id: "board-1"
    category: "cutting board"
    position: [0.0, 0.2, 0.01]
  - id: "salt-1"
    category: "shaker"
    position: [-0.35, 0.72, 0.045]
    contents: "salt"
