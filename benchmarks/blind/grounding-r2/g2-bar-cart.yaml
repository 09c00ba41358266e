name: "g2-bar-cart"
batch: "grounding-r2"
description: "A brass bar cart. On the top shelf, left to right: a bottle of Jack Daniel's whiskey, a bottle of Smirnoff vodka, a blue bottle of Bombay Sapphire gin, a bottle of Schweppes tonic water, a can of Coca-Cola and a steel cocktail shaker. In front of them: a small bowl of lemon wedges, two empty tumblers, a jigger and a bottle opener."
requests:
  - text: "pour me some liquor, any spirit will do"
    kind: "category"
    targets: ["jack-1", "smirnoff-1", "gin-1"]
  - text: "something to drink that's not alcoholic"
    kind: "negation"
    targets: ["tonic-1", "coke-1"]
  - text: "the Smirnoff"
    kind: "brand"
    targets: ["smirnoff-1"]
  - text: "something to pop the cap off this beer"
    kind: "use"
    targets: ["opener-1"]
  - text: "gin or vodka, I'm easy"
    kind: "alternative"
    targets: ["gin-1", "smirnoff-1"]
  - text: "that bottle on the far left"
    kind: "reference"
    targets: ["jack-1"]
objects:
  - id: "jack-1"
    category: "bottle"
    position: [-0.45, 0.4, 0.14]
    brand: "jack daniel's"
    contents: "whiskey"
  - id: "smirnoff-1"
    category: "bottle"
    position: [-0.32, 0.4, 0.14]
    brand: "smirnoff"
    contents: "vodka"
  - id: "gin-1"
    category: "bottle"
    position: [-0.19, 0.4, 0.14]
    brand: "bombay sapphire"
    contents: "gin"
    color: "blue"
  - id: "tonic-1"
    category: "bottle"
    position: [-0.06, 0.4, 0.1]
    brand: "schweppes"
    contents: "tonic water"
  - id: "coke-1"
    category: "can"
    position: [0.07, 0.4, 0.06]
    brand: "coca-cola"
    contents: "cola"
  - id: "shaker-1"
    category: "cocktail shaker"
    position: [0.2, 0.4, 0.1]
    material: "steel"
  - id: "lemons-1"
    category: "bowl"
    position: [-0.25, 0.2, 0.03]
    contents: "lemon wedges"
    size: 1
  - id: "tumbler-1"
    category: "tumbler"
    position: [0.0, 0.2, 0.05]
    state: "empty"
  - id: "tumbler-2"
    category: "tumbler"
    position: [0.12, 0.2, 0.05]
    state: "empty"
  - id: "jigger-1"
    category: "jigger"
    position: [0.3, 0.25, 0.03]
  - id: "opener-1"
    category: "bottle opener"
    position: [0.42, 0.2, 0.01]
