name: "g2-garden-tools-seeds"
batch: "grounding-r2"
description: "Potting bench by the shed. Three seed packets in a row: sunflower, basil and tomato. Then a hand rake, a hose nozzle, an empty yellow watering can, a bag of Scotts fertilizer, a pair of clean gardening gloves, a ball of twine and Fiskars pruners."
requests:
  - text: "seeds for something I can actually eat"
    kind: "combined"
    targets: ["seed-basil", "seed-tom"]
    why: "sunflowers are grown here for the flowers, though their seeds are edible"
  - text: "a seed packet that's not the tomatoes"
    kind: "negation"
    targets: ["seed-sun", "seed-basil"]
  - text: "something to tie the tomato plant to the stake"
    kind: "use"
    targets: ["twine-1"]
  - text: "I want to protect my hands, these roses are thorny"
    kind: "need"
    targets: ["gloves-1"]
  - text: "the Fiskars"
    kind: "brand"
    targets: ["pruners-1"]
  - text: "the watering can's empty - bring it to me and I'll fill it at the tap"
    kind: "reference"
    targets: ["wcan-1"]
objects:
  - id: "seed-sun"
    category: "packet"
    position: [-0.45, 0.25, 0.005]
    contents: "sunflower seeds"
  - id: "seed-basil"
    category: "packet"
    position: [-0.35, 0.25, 0.005]
    contents: "basil seeds"
  - id: "seed-tom"
    category: "packet"
    position: [-0.25, 0.25, 0.005]
    contents: "tomato seeds"
  - id: "rake-1"
    category: "hand rake"
    position: [-0.05, 0.25, 0.02]
  - id: "nozzle-1"
    category: "hose nozzle"
    position: [0.02, 0.5, 0.03]
  - id: "wcan-1"
    category: "watering can"
    position: [0.22, 0.52, 0.15]
    color: "yellow"
    state: "empty"
  - id: "scotts-1"
    category: "bag"
    position: [-0.3, 0.58, 0.15]
    brand: "scotts"
    contents: "fertilizer"
  - id: "gloves-1"
    category: "gloves"
    position: [0.25, 0.25, 0.02]
    state: "clean"
  - id: "twine-1"
    category: "twine"
    position: [0.4, 0.25, 0.04]
    kind: "ball"
  - id: "pruners-1"
    category: "pruners"
    position: [0.47, 0.45, 0.02]
    brand: "fiskars"
