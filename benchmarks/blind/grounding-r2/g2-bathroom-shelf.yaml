name: "g2-bathroom-shelf"
batch: "grounding-r2"
description: "A bathroom shelf holding, left to right: a tube of Colgate toothpaste; a glass cup with a blue toothbrush and a green toothbrush standing in it; a bottle of Head & Shoulders shampoo; a bottle of Dove body wash; an Old Spice deodorant stick; a disposable razor; a pink hairbrush; and a folded white hand towel."
requests:
  - text: "I want to brush my teeth before bed"
    kind: "need"
    targets: ["paste-1", "tb-blue", "tb-green"]
    why: "either toothbrush or the toothpaste is part of what's needed"
  - text: "the toothbrush that isn't blue"
    kind: "negation"
    targets: ["tb-green"]
  - text: "pass me the Head & Shoulders"
    kind: "brand"
    targets: ["shampoo-1"]
  - text: "something to dry my hands on"
    kind: "use"
    targets: ["towel-1"]
objects:
  - id: "paste-1"
    category: "tube"
    position: [-0.47, 0.2, 0.02]
    brand: "colgate"
    contents: "toothpaste"
  - id: "cup-1"
    category: "cup"
    position: [-0.32, 0.2, 0.05]
    material: "glass"
  - id: "tb-blue"
    category: "toothbrush"
    position: [-0.33, 0.2, 0.1]
    in: "cup-1"
    color: "blue"
  - id: "tb-green"
    category: "toothbrush"
    position: [-0.31, 0.2, 0.1]
    in: "cup-1"
    color: "green"
  - id: "shampoo-1"
    category: "bottle"
    position: [-0.15, 0.22, 0.1]
    brand: "head & shoulders"
    contents: "shampoo"
  - id: "wash-1"
    category: "bottle"
    position: [-0.02, 0.22, 0.1]
    brand: "dove"
    contents: "body wash"
  - id: "deo-1"
    category: "deodorant"
    position: [0.12, 0.2, 0.06]
    brand: "old spice"
    kind: "stick"
  - id: "razor-1"
    category: "razor"
    position: [0.24, 0.18, 0.01]
    kind: "disposable"
  - id: "brush-1"
    category: "hairbrush"
    position: [0.38, 0.2, 0.02]
    color: "pink"
  - id: "towel-1"
    category: "towel"
    position: [0.55, 0.22, 0.03]
    color: "white"
    state: "folded"
    kind: "hand"
