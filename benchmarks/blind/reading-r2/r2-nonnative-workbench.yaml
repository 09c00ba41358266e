name: "r2-nonnative-workbench"
batch: "reading-r2"
style: "non-native"
description: "At the workbench you find a saw, it is laying on the left. Beside of the saw are the three clamps, all of them orange, one behind other. In the center stay a plank of wood and on the plank is two pieces sandpaper. Right from the plank there is box with screws, and also a tin from varnish. The ear protectors is at the back, at right side."
requests:
  - text: "a clamp"
    targets: ["clamp-1", "clamp-2", "clamp-3"]
  - text: "a piece of sandpaper"
    targets: ["sand-1", "sand-2"]
  - text: "the screws"
    targets: ["box-1"]
  - text: "the drill"
    targets: []
objects:
  - id: "saw-1"
    category: "saw"
    position: [-0.45, 0.38, 0.01]
  - id: "clamp-1"
    category: "clamp"
    position: [-0.28, 0.28, 0.03]
    color: "orange"
  - id: "clamp-2"
    category: "clamp"
    position: [-0.28, 0.38, 0.03]
    color: "orange"
  - id: "clamp-3"
    category: "clamp"
    position: [-0.28, 0.48, 0.03]
    color: "orange"
  - id: "plank-1"
    category: "plank"
    position: [0.0, 0.4, 0.01]
    material: "wood"
  - id: "sand-1"
    category: "sandpaper"
    position: [-0.05, 0.4, 0.021]
    rests_on: "plank-1"
  - id: "sand-2"
    category: "sandpaper"
    position: [0.05, 0.4, 0.021]
    rests_on: "plank-1"
  - id: "box-1"
    category: "box"
    position: [0.28, 0.4, 0.03]
    contents: "screw"
  - id: "tin-1"
    category: "tin"
    position: [0.4, 0.4, 0.05]
    contents: "varnish"
  - id: "ear-1"
    category: "ear protectors"
    position: [0.42, 0.72, 0.05]
