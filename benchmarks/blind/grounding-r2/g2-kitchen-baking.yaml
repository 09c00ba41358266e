name: "g2-kitchen-baking"
batch: "grounding-r2"
description: "The kitchen counter is set up for baking. At the back: a bag of King Arthur flour, a bag of white sugar, a carton of eggs, and a stick of butter softening on a saucer. In front: a glass measuring cup, a wooden spoon, a metal whisk and a large mixing bowl, still empty. On the right are a bottle of vanilla extract, a bar of Ghirardelli dark chocolate and an oven mitt."
requests:
  - text: "something to beat the eggs with"
    kind: "use"
    targets: ["whisk-1"]
    why: "a wooden spoon is a poor egg beater; the whisk is the obvious pick"
  - text: "pass the Ghirardelli"
    kind: "brand"
    targets: ["choc-1"]
  - text: "anything sweet?"
    kind: "property"
    targets: ["sugar-1", "choc-1"]
    why: "vanilla extract smells sweet but tastes bitter"
  - text: "I've got to get the tray out of the hot oven"
    kind: "need"
    targets: ["mitt-1"]
  - text: "the thing sitting on the saucer"
    kind: "reference"
    targets: ["butter-1"]
objects:
  - id: "flour-1"
    category: "bag"
    position: [-0.45, 0.52, 0.12]
    brand: "king arthur"
    contents: "flour"
  - id: "sugar-1"
    category: "bag"
    position: [-0.3, 0.52, 0.12]
    contents: "sugar"
    color: "white"
  - id: "eggs-1"
    category: "carton"
    position: [-0.1, 0.55, 0.04]
    contents: "eggs"
  - id: "saucer-1"
    category: "saucer"
    position: [0.1, 0.55, 0.01]
  - id: "butter-1"
    category: "butter"
    position: [0.1, 0.55, 0.03]
    rests_on: "saucer-1"
    state: "softened"
  - id: "cup-1"
    category: "measuring cup"
    position: [-0.4, 0.25, 0.05]
    material: "glass"
  - id: "wspoon-1"
    category: "spoon"
    position: [-0.25, 0.22, 0.01]
    material: "wood"
  - id: "whisk-1"
    category: "whisk"
    position: [-0.12, 0.22, 0.02]
    material: "metal"
  - id: "bowl-1"
    category: "bowl"
    position: [0.1, 0.28, 0.08]
    kind: "mixing"
    state: "empty"
    size: 2
  - id: "vanilla-1"
    category: "bottle"
    position: [0.3, 0.42, 0.05]
    contents: "vanilla extract"
  - id: "choc-1"
    category: "chocolate"
    position: [0.3, 0.2, 0.01]
    brand: "ghirardelli"
    kind: "dark"
  - id: "mitt-1"
    category: "oven mitt"
    position: [0.45, 0.3, 0.02]
