name: "g3a-breakfast-counter"
batch: "grounding-r3a"
description: >
  A kitchen counter set for breakfast. There is a blue mug of hot coffee, a
  glass of orange juice, a carton of milk, a box of Cheerios, a jar of Nutella,
  a butter knife and a toaster. A white bowl holds a banana and a red apple.
requests:
  - text: "ugh I'm so thirsty, could you pass me something?"
    kind: "need"
    targets: ["mug-1", "glass-1", "milk-1"]
    why: "every drink on the counter: coffee, orange juice and milk"
  - text: "Nutella please"
    kind: "brand"
    targets: ["nutella-1"]
  - text: "I need something to spread butter on my toast with"
    kind: "use"
    targets: ["knife-1"]
  - text: "can I have a piece of fruit that isn't the banana?"
    kind: "negation"
    targets: ["apple-1"]
  - text: "is there anything with caffeine in it?"
    kind: "property"
    targets: ["mug-1"]
  - text: "a cold drink without caffeine, if you don't mind"
    kind: "combined"
    targets: ["glass-1", "milk-1"]
objects:
  - id: "mug-1"
    category: "mug"
    contents: "coffee"
    color: "blue"
    state: "hot"
    position: [-0.35, 0.22, 0.05]
  - id: "glass-1"
    category: "glass"
    contents: "orange juice"
    position: [-0.2, 0.18, 0.06]
  - id: "milk-1"
    category: "carton"
    contents: "milk"
    position: [-0.05, 0.45, 0.1]
  - id: "cereal-1"
    category: "box"
    brand: "cheerios"
    contents: "cereal"
    position: [0.12, 0.55, 0.15]
  - id: "nutella-1"
    category: "jar"
    brand: "nutella"
    contents: "chocolate hazelnut spread"
    position: [0.2, 0.25, 0.05]
  - id: "knife-1"
    category: "butter knife"
    position: [0.3, 0.15, 0.01]
  - id: "toaster-1"
    category: "toaster"
    position: [0.45, 0.5, 0.1]
  - id: "bowl-1"
    category: "bowl"
    color: "white"
    position: [-0.4, 0.5, 0.04]
  - id: "banana-1"
    category: "banana"
    in: "bowl-1"
    position: [-0.42, 0.5, 0.06]
  - id: "apple-1"
    category: "apple"
    color: "red"
    in: "bowl-1"
    position: [-0.37, 0.52, 0.07]
