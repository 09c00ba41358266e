name: "g2-breakfast-table"
batch: "grounding-r2"
description: "Breakfast is laid out on the dining table. There's a glass of orange juice, a blue mug of tea that's gone lukewarm, a carton of milk, a jar of honey, a jar of strawberry jam, a small white sugar bowl, and a plate with two slices of toast on it. A spoon, a fork and a butter knife lie around the plate, and a butter dish with butter in it sits at the far right end."
requests:
  - text: "my tea's a bit bitter, got anything to sweeten it?"
    kind: "need"
    targets: ["sugar-1", "honey-1"]
    why: "jam is sweet too, but nobody stirs jam into tea"
  - text: "a fork or a spoon, whichever"
    kind: "alternative"
    targets: ["fork-1", "spoon-1"]
  - text: "pass me the jar over by the milk"
    kind: "reference"
    targets: ["honey-1"]
  - text: "something sweet I can spread on my toast"
    kind: "combined"
    targets: ["honey-1", "jam-1"]
    why: "butter spreads but isn't sweet"
  - text: "I need a utensil, any utensil"
    kind: "category"
    targets: ["spoon-1", "fork-1", "bknife-1"]
objects:
  - id: "oj-1"
    category: "glass"
    position: [-0.45, 0.25, 0.07]
    contents: "orange juice"
  - id: "tea-1"
    category: "mug"
    position: [-0.3, 0.25, 0.05]
    contents: "tea"
    color: "blue"
    temperature: "lukewarm"
  - id: "milk-1"
    category: "carton"
    position: [-0.4, 0.5, 0.1]
    contents: "milk"
  - id: "honey-1"
    category: "jar"
    position: [-0.15, 0.5, 0.06]
    contents: "honey"
  - id: "jam-1"
    category: "jar"
    position: [0.3, 0.42, 0.06]
    contents: "jam"
    flavor: "strawberry"
  - id: "sugar-1"
    category: "bowl"
    position: [-0.15, 0.3, 0.04]
    contents: "sugar"
    color: "white"
    size: 1
  - id: "plate-1"
    category: "plate"
    position: [0.1, 0.25, 0.01]
  - id: "toast-1"
    category: "toast"
    position: [0.05, 0.25, 0.02]
    rests_on: "plate-1"
  - id: "toast-2"
    category: "toast"
    position: [0.15, 0.25, 0.02]
    rests_on: "plate-1"
  - id: "spoon-1"
    category: "spoon"
    position: [0.26, 0.18, 0.01]
  - id: "fork-1"
    category: "fork"
    position: [-0.06, 0.14, 0.01]
  - id: "bknife-1"
    category: "knife"
    position: [0.34, 0.18, 0.01]
    kind: "butter"
  - id: "butter-1"
    category: "butter dish"
    position: [0.45, 0.6, 0.03]
    contents: "butter"
