name: "r2-typos-chopping-board"
batch: "reading-r2"
style: "typos"
description: "Theres a chopping bord in the midle of the counter with an onoin and two carots on it. A frying pan to the rite of the bord, with a woden spoon in the pan. Salt and peper shakers at the back, salt on the left."
requests:
  - text: "a carrot"
    targets: ["carrot-1", "carrot-2"]
  - text: "the onion"
    targets: ["onion-1"]
  - text: "the wooden spoon"
    targets: ["spoon-1"]
  - text: "the pepper"
    targets: ["pepper-1"]
objects:
  - id: "board-1"
    category: "chopping board"
    position: [0.0, 0.35, 0.01]
  - id: "onion-1"
    category: "onion"
    position: [-0.06, 0.35, 0.05]
    rests_on: "board-1"
  - id: "carrot-1"
    category: "carrot"
    position: [0.04, 0.32, 0.035]
    rests_on: "board-1"
  - id: "carrot-2"
    category: "carrot"
    position: [0.04, 0.38, 0.035]
    rests_on: "board-1"
  - id: "pan-1"
    category: "frying pan"
    position: [0.32, 0.35, 0.025]
  - id: "spoon-1"
    category: "spoon"
    position: [0.32, 0.35, 0.03]
    in: "pan-1"
    material: "wood"
  - id: "salt-1"
    category: "shaker"
    position: [-0.05, 0.7, 0.045]
    contents: "salt"
  - id: "pepper-1"
    category: "shaker"
    position: [0.05, 0.7, 0.045]
    contents: "pepper"
