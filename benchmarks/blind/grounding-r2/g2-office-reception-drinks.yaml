name: "g2-office-reception-drinks"
batch: "grounding-r2"
description: "A side table in the office reception. There's a carafe of hot coffee, a box of assorted Twinings tea bags, a kettle of hot water, a stack of paper cups, a pitcher of iced water with lemon slices, three bottles of San Pellegrino sparkling water, a bowl of sugar packets, a jug of milk and a plate of biscuits."
requests:
  - text: "anything sparkling?"
    kind: "property"
    targets: ["pell-1", "pell-2", "pell-3"]
  - text: "I'm parched"
    kind: "need"
    targets: ["pitcher-1", "pell-1", "pell-2", "pell-3"]
    why: "hot coffee is not what a parched person reaches for"
  - text: "coffee or tea, whichever"
    kind: "alternative"
    targets: ["carafe-1", "twinings-1"]
    why: "the tea is in bag form"
  - text: "could I have a cookie?"
    kind: "category"
    targets: ["biscuits-1"]
    why: "biscuits are cookies"
  - text: "one of the San Pellegrinos"
    kind: "brand"
    targets: ["pell-1", "pell-2", "pell-3"]
objects:
  - id: "carafe-1"
    category: "carafe"
    position: [-0.45, 0.45, 0.12]
    contents: "coffee"
    temperature: "hot"
  - id: "twinings-1"
    category: "box"
    position: [-0.3, 0.22, 0.04]
    brand: "twinings"
    contents: "tea bags"
  - id: "kettle-1"
    category: "kettle"
    position: [-0.22, 0.5, 0.12]
    contents: "water"
    temperature: "hot"
  - id: "cups-1"
    category: "paper cup"
    position: [-0.07, 0.22, 0.06]
    quantity: "stack"
  - id: "pitcher-1"
    category: "pitcher"
    position: [0.03, 0.5, 0.12]
    contents: "water"
    temperature: "cold"
    note: "lemon slices"
  - id: "pell-1"
    category: "bottle"
    position: [0.2, 0.48, 0.11]
    brand: "san pellegrino"
    contents: "sparkling water"
  - id: "pell-2"
    category: "bottle"
    position: [0.28, 0.48, 0.11]
    brand: "san pellegrino"
    contents: "sparkling water"
  - id: "pell-3"
    category: "bottle"
    position: [0.36, 0.48, 0.11]
    brand: "san pellegrino"
    contents: "sparkling water"
  - id: "sugar-1"
    category: "bowl"
    position: [0.12, 0.2, 0.03]
    contents: "sugar packets"
  - id: "milk-1"
    category: "jug"
    position: [0.28, 0.22, 0.07]
    contents: "milk"
  - id: "biscuits-1"
    category: "plate"
    position: [0.48, 0.2, 0.02]
    contents: "biscuits"
