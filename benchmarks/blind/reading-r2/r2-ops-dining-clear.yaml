name: "r2-ops-dining-clear"
batch: "reading-r2"
style: "operator-notes"
description: "Dining table, clearing run. Dinner plate 0.30 m out on the centreline, dirty, fork resting on it. Second plate, clean, 0.35 m to its right. Water jug 0.60 m out, 0.10 m left of centre, full. Two tumblers directly in front of the jug, 8 cm apart, both empty. Folded napkin 0.25 m left of the dirty plate."
requests:
  - text: "the dirty plate"
    targets: ["plate-1"]
  - text: "a glass"
    targets: ["tumbler-1", "tumbler-2"]
  - text: "the water"
    targets: ["jug-1"]
  - text: "a knife"
    targets: []
objects:
  - id: "plate-1"
    category: "plate"
    position: [0.0, 0.3, 0.01]
    state: "dirty"
  - id: "fork-1"
    category: "fork"
    position: [0.0, 0.3, 0.025]
    rests_on: "plate-1"
  - id: "plate-2"
    category: "plate"
    position: [0.35, 0.3, 0.01]
    state: "clean"
  - id: "jug-1"
    category: "jug"
    position: [-0.1, 0.6, 0.1]
    contents: "water"
    state: "full"
  - id: "tumbler-1"
    category: "tumbler"
    position: [-0.14, 0.48, 0.05]
    state: "empty"
  - id: "tumbler-2"
    category: "tumbler"
    position: [-0.06, 0.48, 0.05]
    state: "empty"
  - id: "napkin-1"
    category: "napkin"
    position: [-0.25, 0.3, 0.01]
    state: "folded"
