name: "g2-bar-cart-mixers"
batch: "grounding-r2"
description: "Bar cart stocked for cocktails: Bacardi white rum, Patron tequila, Baileys Irish cream, a can of Sprite, a little bottle of Angostura bitters, a carton of orange juice, a bowl of limes, an ice bucket full of ice, a corkscrew, a stack of coasters, and an empty tall glass with a straw in it."
requests:
  - text: "a shot of the Patron"
    kind: "brand"
    targets: ["patron-1"]
  - text: "a mixer without any alcohol"
    kind: "negation"
    targets: ["sprite-1", "oj-1"]
    why: "Angostura bitters are about 45% alcohol"
  - text: "something creamy and boozy"
    kind: "combined"
    targets: ["baileys-1"]
  - text: "something to open a bottle of wine"
    kind: "use"
    targets: ["corkscrew-1"]
  - text: "is there any champagne?"
    kind: "category"
    targets: []
    why: "no champagne on the cart"
  - text: "something bitter for my old fashioned"
    kind: "property"
    targets: ["bitters-1"]
objects:
  - id: "bacardi-1"
    category: "bottle"
    position: [-0.45, 0.42, 0.14]
    brand: "bacardi"
    contents: "rum"
    kind: "white"
  - id: "patron-1"
    category: "bottle"
    position: [-0.3, 0.42, 0.12]
    brand: "patron"
    contents: "tequila"
  - id: "baileys-1"
    category: "bottle"
    position: [-0.15, 0.42, 0.13]
    brand: "baileys"
    contents: "irish cream"
  - id: "sprite-1"
    category: "can"
    position: [0.0, 0.42, 0.06]
    brand: "sprite"
    flavor: "lemon-lime"
  - id: "bitters-1"
    category: "bottle"
    position: [0.1, 0.25, 0.06]
    brand: "angostura"
    contents: "bitters"
    size: 1
  - id: "oj-1"
    category: "carton"
    position: [0.15, 0.48, 0.1]
    contents: "orange juice"
  - id: "limes-1"
    category: "bowl"
    position: [0.35, 0.25, 0.04]
    contents: "limes"
  - id: "ice-1"
    category: "ice bucket"
    position: [0.35, 0.52, 0.1]
    contents: "ice"
    temperature: "cold"
  - id: "corkscrew-1"
    category: "corkscrew"
    position: [-0.28, 0.15, 0.01]
  - id: "coasters-1"
    category: "coaster"
    position: [-0.1, 0.15, 0.01]
    quantity: "stack"
  - id: "glass-1"
    category: "glass"
    position: [-0.45, 0.18, 0.08]
    kind: "tall"
    state: "empty"
    note: "straw in it"
