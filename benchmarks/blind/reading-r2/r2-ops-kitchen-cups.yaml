name: "r2-ops-kitchen-cups"
batch: "reading-r2"
style: "operator-notes"
description: "Three cups in a line parallel to the front edge, 0.45 m out, spaced 0.10 m, centre cup on the centreline. Colours left to right: white, white, black. Sponge 0.15 m in front of the black cup. Dish rack 0.30 m left of the leftmost cup, same depth. Kettle directly behind the centre cup, about 0.20 m further back."
requests:
  - text: "a white cup"
    targets: ["cup-1", "cup-2"]
  - text: "the black cup"
    targets: ["cup-3"]
  - text: "the cup in the middle"
    targets: ["cup-2"]
  - text: "a plate"
    targets: []
objects:
  - id: "cup-1"
    category: "cup"
    position: [-0.1, 0.45, 0.05]
    color: "white"
  - id: "cup-2"
    category: "cup"
    position: [0.0, 0.45, 0.05]
    color: "white"
  - id: "cup-3"
    category: "cup"
    position: [0.1, 0.45, 0.05]
    color: "black"
  - id: "sponge-1"
    category: "sponge"
    position: [0.1, 0.3, 0.02]
  - id: "rack-1"
    category: "dish rack"
    position: [-0.4, 0.45, 0.06]
  - id: "kettle-1"
    category: "kettle"
    position: [0.0, 0.65, 0.1]
