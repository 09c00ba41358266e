name: "r2-nonnative-kitchen-bowls"
batch: "reading-r2"
style: "non-native"
description: "On the kitchen table there are the two bowls, one is big and one is more small. In the big bowl is three tomatoes. The small bowl is empty, it stands at right of the big one. Left from the bowls is standing a bottle of olive oil, and behind of it the pepper mill. Near to the front there is a bread, a long one, it lays on the wooden board."
requests:
  - text: "the small bowl"
    targets: ["bowl-small"]
  - text: "a tomato"
    targets: ["tomato-1", "tomato-2", "tomato-3"]
  - text: "the olive oil"
    targets: ["bottle-1"]
  - text: "some bread"
    targets: ["bread-1"]
objects:
  - id: "bowl-big"
    category: "bowl"
    position: [0.0, 0.42, 0.05]
    size: 2
  - id: "tomato-1"
    category: "tomato"
    position: [-0.04, 0.42, 0.05]
    in: "bowl-big"
  - id: "tomato-2"
    category: "tomato"
    position: [0.04, 0.42, 0.05]
    in: "bowl-big"
  - id: "tomato-3"
    category: "tomato"
    position: [0.0, 0.46, 0.06]
    in: "bowl-big"
  - id: "bowl-small"
    category: "bowl"
    position: [0.22, 0.42, 0.03]
    size: 1
    state: "empty"
  - id: "bottle-1"
    category: "bottle"
    position: [-0.26, 0.42, 0.12]
    contents: "olive oil"
  - id: "mill-1"
    category: "pepper mill"
    position: [-0.26, 0.58, 0.08]
  - id: "board-1"
    category: "board"
    position: [0.0, 0.15, 0.01]
    material: "wood"
  - id: "bread-1"
    category: "bread"
    position: [0.0, 0.15, 0.04]
    rests_on: "board-1"
    shape: "long"
