name: "r3a-operator-notes-dinner-for-two"
style: "operator-notes"
batch: "reading-r3a"
description: >
  Two place settings: near setting centred at x=0.00, y=0.15; far setting
  centred at x=0.00, y=0.75. Left/right below are from my side of the table,
  not the diner's. Each setting: dinner plate at centre, fork 0.15 m left of the
  plate, knife 0.15 m right, wine glass 0.12 m behind the knife. Centrepiece at
  (0.00, 0.45): brass candle holder with one white candle in it. Salt shaker at
  x=-0.10 and pepper shaker at x=+0.10, both y=0.45.
requests:
  - text: "the fork from the far setting"
    targets: ["fork-2"]
  - text: "pass me a knife"
    targets: ["knife-1", "knife-2"]
  - text: "the wine glass nearest to me"
    targets: ["glass-1"]
  - text: "the candle"
    targets: ["candle-1"]
  - text: "could I have the pepper"
    targets: ["pepper-1"]
objects:
  - id: "plate-1"
    category: "plate"
    position: [0.00, 0.15, 0.01]
    kind: "dinner"
  - id: "fork-1"
    category: "fork"
    position: [-0.15, 0.15, 0.005]
  - id: "knife-1"
    category: "knife"
    position: [0.15, 0.15, 0.005]
  - id: "glass-1"
    category: "wine glass"
    position: [0.15, 0.27, 0.09]
  - id: "plate-2"
    category: "plate"
    position: [0.00, 0.75, 0.01]
    kind: "dinner"
  - id: "fork-2"
    category: "fork"
    position: [-0.15, 0.75, 0.005]
  - id: "knife-2"
    category: "knife"
    position: [0.15, 0.75, 0.005]
  - id: "glass-2"
    category: "wine glass"
    position: [0.15, 0.87, 0.09]
  - id: "holder-1"
    category: "candle holder"
    position: [0.00, 0.45, 0.03]
    material: "brass"
  - id: "candle-1"
    category: "candle"
    position: [0.00, 0.45, 0.12]
    in: "holder-1"
    color: "white"
  - id: "salt-1"
    category: "salt shaker"
    position: [-0.10, 0.45, 0.04]
  - id: "pepper-1"
    category: "pepper shaker"
    position: [0.10, 0.45, 0.04]
