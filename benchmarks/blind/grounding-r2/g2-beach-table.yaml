name: "g2-beach-table"
batch: "grounding-r2"
description: "A folding table at the beach with a bottle of Coppertone SPF 50 sunscreen, a bottle of green aloe vera gel, sunglasses, a cold can of Sprite, a cold bottle of Corona, a cold bottle of Dasani water, another bottle of water that's gone warm in the sun, a bag of Cheetos, a peach, a folded beach towel and an orange frisbee."
requests:
  - text: "I think I got sunburnt"
    kind: "need"
    targets: ["aloe-1"]
    why: "sunscreen prevents a burn; aloe soothes one"
  - text: "a cold bottle of water"
    kind: "combined"
    targets: ["dasani-1"]
  - text: "a cold drink that's not alcoholic"
    kind: "negation"
    targets: ["sprite-1", "dasani-1"]
  - text: "Cheetos or a peach, I'm peckish"
    kind: "alternative"
    targets: ["cheetos-1", "peach-1"]
  - text: "the Coppertone"
    kind: "brand"
    targets: ["copper-1"]
  - text: "a cold beer in a can"
    kind: "combined"
    targets: []
    why: "the only beer is the bottled Corona"
objects:
  - id: "copper-1"
    category: "bottle"
    position: [-0.45, 0.3, 0.08]
    brand: "coppertone"
    contents: "sunscreen"
    spf: "50"
  - id: "aloe-1"
    category: "bottle"
    position: [-0.33, 0.3, 0.08]
    contents: "aloe vera gel"
    color: "green"
  - id: "sunglasses-1"
    category: "sunglasses"
    position: [-0.2, 0.18, 0.01]
  - id: "sprite-1"
    category: "can"
    position: [-0.05, 0.42, 0.06]
    brand: "sprite"
    temperature: "cold"
  - id: "corona-1"
    category: "bottle"
    position: [0.07, 0.42, 0.11]
    brand: "corona"
    contents: "beer"
    temperature: "cold"
  - id: "dasani-1"
    category: "bottle"
    position: [0.19, 0.42, 0.11]
    brand: "dasani"
    contents: "water"
    temperature: "cold"
  - id: "water-warm"
    category: "bottle"
    position: [0.31, 0.42, 0.11]
    contents: "water"
    temperature: "warm"
  - id: "cheetos-1"
    category: "bag"
    position: [0.45, 0.25, 0.08]
    brand: "cheetos"
  - id: "peach-1"
    category: "peach"
    position: [0.1, 0.2, 0.04]
  - id: "towel-1"
    category: "towel"
    position: [-0.2, 0.62, 0.04]
    kind: "beach"
    state: "folded"
  - id: "frisbee-1"
    category: "frisbee"
    position: [0.3, 0.66, 0.01]
    color: "orange"
