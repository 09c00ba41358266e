name: "g2-picnic-desserts"
batch: "grounding-r2"
description: "The dessert end of the picnic table has a box of Oreos, a tray of chocolate brownies, a bowl of strawberries, a lemon tart and a bag of Haribo gummy bears. There's also a jug of iced tea, a stack of paper plates, two plastic forks and a cake knife."
requests:
  - text: "something sweet that isn't chocolate"
    kind: "combined"
    targets: ["straw-1", "tart-1", "haribo-1"]
    why: "Oreos are chocolate cookies"
  - text: "where'd the Haribo go? pass it over"
    kind: "brand"
    targets: ["haribo-1"]
  - text: "is there some fruit?"
    kind: "category"
    targets: ["straw-1"]
    why: "a lemon tart is a dessert, not fruit"
  - text: "something to slice the tart with"
    kind: "use"
    targets: ["cakeknife-1"]
  - text: "got anything cold?"
    kind: "property"
    targets: ["jug-1"]
objects:
  - id: "oreo-1"
    category: "box"
    position: [-0.45, 0.3, 0.04]
    brand: "oreo"
    contents: "cookies"
  - id: "brownies-1"
    category: "tray"
    position: [-0.25, 0.4, 0.03]
    contents: "brownies"
    flavor: "chocolate"
  - id: "straw-1"
    category: "bowl"
    position: [-0.05, 0.3, 0.04]
    contents: "strawberries"
    color: "red"
  - id: "tart-1"
    category: "tart"
    position: [0.15, 0.42, 0.03]
    flavor: "lemon"
  - id: "haribo-1"
    category: "bag"
    position: [0.3, 0.25, 0.03]
    brand: "haribo"
    contents: "gummy bears"
  - id: "jug-1"
    category: "jug"
    position: [0.42, 0.55, 0.12]
    contents: "iced tea"
    temperature: "cold"
  - id: "plates-1"
    category: "paper plate"
    position: [-0.35, 0.62, 0.02]
    quantity: "stack"
  - id: "fork-1"
    category: "fork"
    position: [-0.12, 0.15, 0.005]
    material: "plastic"
  - id: "fork-2"
    category: "fork"
    position: [-0.06, 0.15, 0.005]
    material: "plastic"
  - id: "cakeknife-1"
    category: "knife"
    position: [0.18, 0.18, 0.01]
    kind: "cake"
