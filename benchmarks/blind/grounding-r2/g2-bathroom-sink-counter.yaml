name: "g2-bathroom-sink-counter"
batch: "grounding-r2"
description: "Bathroom sink counter: Softsoap pump bottle of hand soap, bottle of Listerine mouthwash, tube of Crest toothpaste, can of Gillette shaving foam, a razor, a box of Kleenex, a hair dryer, a comb, a glass jar of cotton balls and a bottle of Nivea lotion."
requests:
  - text: "I've got a runny nose"
    kind: "need"
    targets: ["kleenex-1"]
  - text: "my hands are really dry"
    kind: "need"
    targets: ["nivea-1"]
  - text: "something to freshen my breath"
    kind: "use"
    targets: ["listerine-1", "crest-1"]
    why: "mouthwash is the obvious one; toothpaste does the job too"
  - text: "a bottle that isn't the soap"
    kind: "negation"
    targets: ["listerine-1", "nivea-1"]
    why: "the shaving foam is a can"
  - text: "where's the Gillette?"
    kind: "brand"
    targets: ["foam-1"]
  - text: "anything I can floss with?"
    kind: "use"
    targets: []
    why: "no floss here"
objects:
  - id: "soap-1"
    category: "bottle"
    position: [-0.45, 0.3, 0.1]
    brand: "softsoap"
    contents: "hand soap"
    kind: "pump"
  - id: "listerine-1"
    category: "bottle"
    position: [-0.3, 0.3, 0.12]
    brand: "listerine"
    contents: "mouthwash"
  - id: "crest-1"
    category: "tube"
    position: [-0.15, 0.22, 0.02]
    brand: "crest"
    contents: "toothpaste"
  - id: "foam-1"
    category: "can"
    position: [0.0, 0.35, 0.1]
    brand: "gillette"
    contents: "shaving foam"
  - id: "razor-1"
    category: "razor"
    position: [0.12, 0.22, 0.01]
  - id: "kleenex-1"
    category: "box"
    position: [0.3, 0.35, 0.06]
    brand: "kleenex"
    contents: "tissues"
  - id: "dryer-1"
    category: "hair dryer"
    position: [0.1, 0.58, 0.08]
  - id: "comb-1"
    category: "comb"
    position: [0.4, 0.18, 0.005]
  - id: "jar-1"
    category: "jar"
    position: [-0.3, 0.58, 0.06]
    contents: "cotton balls"
    material: "glass"
  - id: "nivea-1"
    category: "bottle"
    position: [0.45, 0.52, 0.09]
    brand: "nivea"
    contents: "lotion"
