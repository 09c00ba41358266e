name: "g2-dining-dinner"
batch: "grounding-r2"
description: "A dinner table for two. On the left plate, which is dirty, there's a half-eaten steak; the right plate is clean and empty. A steak knife lies between them and a fork sits beside each plate. Behind the plates: a bottle of Barefoot merlot, a wine glass with red wine poured, an empty wine glass and a glass of water. At the very back are a lit candle, a pepper grinder and a salt shaker."
requests:
  - text: "that plate needs washing, can you bring it over to me?"
    kind: "reference"
    targets: ["plate-dirty"]
  - text: "a glass that doesn't have wine in it"
    kind: "negation"
    targets: ["wg-2", "water-1"]
  - text: "any seasoning around here?"
    kind: "category"
    targets: ["pepper-1", "salt-1"]
  - text: "the clean plate, please"
    kind: "combined"
    targets: ["plate-clean"]
  - text: "anything with alcohol in it?"
    kind: "property"
    targets: ["wine-1", "wg-1"]
  - text: "um, a napkin or a paper towel? I spilled a bit"
    kind: "alternative"
    targets: []
    why: "neither is on the table"
objects:
  - id: "plate-dirty"
    category: "plate"
    position: [-0.25, 0.25, 0.01]
    state: "dirty"
  - id: "steak-1"
    category: "steak"
    position: [-0.25, 0.25, 0.03]
    rests_on: "plate-dirty"
    state: "half-eaten"
  - id: "plate-clean"
    category: "plate"
    position: [0.25, 0.25, 0.01]
    state: "clean"
  - id: "sknife-1"
    category: "knife"
    position: [0.0, 0.22, 0.01]
    kind: "steak"
  - id: "fork-1"
    category: "fork"
    position: [-0.43, 0.22, 0.01]
  - id: "fork-2"
    category: "fork"
    position: [0.43, 0.22, 0.01]
  - id: "wine-1"
    category: "bottle"
    position: [0.0, 0.55, 0.15]
    brand: "barefoot"
    contents: "red wine"
    kind: "merlot"
  - id: "wg-1"
    category: "wine glass"
    position: [-0.15, 0.45, 0.1]
    contents: "red wine"
  - id: "wg-2"
    category: "wine glass"
    position: [0.15, 0.45, 0.1]
    state: "empty"
  - id: "water-1"
    category: "glass"
    position: [0.3, 0.5, 0.07]
    contents: "water"
  - id: "candle-1"
    category: "candle"
    position: [-0.35, 0.65, 0.1]
    state: "lit"
  - id: "pepper-1"
    category: "pepper grinder"
    position: [-0.1, 0.68, 0.08]
  - id: "salt-1"
    category: "salt shaker"
    position: [0.08, 0.7, 0.05]
