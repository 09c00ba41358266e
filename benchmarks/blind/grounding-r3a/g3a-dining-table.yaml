name: "g3a-dining-table"
batch: "grounding-r3a"
description: >
  A dining table laid for dinner: a plate of spaghetti, a fork, a salt shaker,
  a pepper grinder, a shaker of Kraft parmesan, a bottle of red wine, a wine
  glass with red wine in it, a glass of water, a basket of bread rolls, a
  white cloth napkin and a lit candle.
requests:
  - text: "could you pass the salt please"
    kind: "category"
    targets: ["salt-1"]
  - text: "this needs something, what can I season it with?"
    kind: "use"
    targets: ["salt-1", "pepper-1", "parmesan-1"]
    why: "salt, pepper and grated parmesan are all things you sprinkle on pasta"
  - text: "oh no, I just dripped sauce on my shirt"
    kind: "need"
    targets: ["napkin-1"]
  - text: "can you hand me that glass of red, I'll top it up"
    kind: "reference"
    targets: ["glass-2"]
  - text: "pass the Kraft"
    kind: "brand"
    targets: ["parmesan-1"]
  - text: "anything alcoholic on the table?"
    kind: "property"
    targets: ["wine-1", "glass-2"]
objects:
  - id: "plate-1"
    category: "plate"
    contents: "spaghetti"
    position: [0.0, 0.2, 0.02]
  - id: "fork-1"
    category: "fork"
    position: [-0.18, 0.2, 0.01]
  - id: "salt-1"
    category: "salt shaker"
    position: [0.25, 0.45, 0.04]
  - id: "pepper-1"
    category: "pepper grinder"
    position: [0.3, 0.48, 0.08]
  - id: "parmesan-1"
    category: "shaker"
    brand: "kraft"
    contents: "parmesan"
    position: [0.35, 0.4, 0.07]
  - id: "wine-1"
    category: "bottle"
    contents: "red wine"
    position: [-0.3, 0.55, 0.15]
  - id: "glass-2"
    category: "wine glass"
    contents: "red wine"
    position: [0.2, 0.3, 0.08]
  - id: "glass-3"
    category: "glass"
    contents: "water"
    position: [0.1, 0.35, 0.06]
  - id: "basket-1"
    category: "basket"
    contents: "bread rolls"
    position: [-0.1, 0.55, 0.05]
  - id: "napkin-1"
    category: "napkin"
    material: "cloth"
    color: "white"
    position: [0.2, 0.15, 0.005]
  - id: "candle-1"
    category: "candle"
    state: "lit"
    position: [0.0, 0.65, 0.1]
