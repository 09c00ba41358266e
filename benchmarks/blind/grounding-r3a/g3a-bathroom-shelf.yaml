name: "g3a-bathroom-shelf"
batch: "grounding-r3a"
description: >
  A bathroom shelf holding a tube of Colgate toothpaste, a green toothbrush, a
  pack of dental floss, a bottle of Head & Shoulders shampoo, a bottle of
  conditioner, a bottle of hand lotion, a razor, a can of Gillette shaving
  cream, a box of Q-tips and a Dove deodorant stick.
requests:
  - text: "I'm hopping in the shower, can you grab me the bottle for my hair... not the conditioner"
    kind: "combined"
    targets: ["shampoo-1"]
  - text: "could you pass me the Q-tips?"
    kind: "brand"
    targets: ["qtips-1"]
  - text: "something for cleaning my teeth please"
    kind: "use"
    targets: ["toothpaste-1", "toothbrush-1", "floss-1"]
  - text: "anything on there that comes in a spray can?"
    kind: "property"
    targets: ["cream-1"]
  - text: "a bottle that isn't the shampoo"
    kind: "negation"
    targets: ["conditioner-1", "lotion-1"]
  - text: "where's the comb"
    kind: "category"
    targets: []
    why: "there is no comb on the shelf"
objects:
  - id: "toothpaste-1"
    category: "tube"
    brand: "colgate"
    contents: "toothpaste"
    position: [-0.4, 0.15, 0.02]
  - id: "toothbrush-1"
    category: "toothbrush"
    color: "green"
    position: [-0.3, 0.12, 0.01]
  - id: "floss-1"
    category: "dental floss"
    position: [-0.2, 0.1, 0.01]
  - id: "shampoo-1"
    category: "bottle"
    brand: "head & shoulders"
    contents: "shampoo"
    position: [-0.1, 0.2, 0.1]
  - id: "conditioner-1"
    category: "bottle"
    contents: "conditioner"
    position: [0.0, 0.2, 0.1]
  - id: "lotion-1"
    category: "bottle"
    contents: "hand lotion"
    position: [0.1, 0.18, 0.08]
  - id: "razor-1"
    category: "razor"
    position: [0.22, 0.1, 0.01]
  - id: "cream-1"
    category: "can"
    brand: "gillette"
    contents: "shaving cream"
    position: [0.3, 0.2, 0.09]
  - id: "qtips-1"
    category: "box"
    brand: "q-tips"
    contents: "cotton swabs"
    position: [0.42, 0.15, 0.04]
  - id: "deodorant-1"
    category: "deodorant"
    brand: "dove"
    kind: "stick"
    position: [0.5, 0.2, 0.06]
