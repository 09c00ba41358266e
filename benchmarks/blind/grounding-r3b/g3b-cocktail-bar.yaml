name: "g3b-cocktail-bar"
batch: "grounding-r3b"
description: >
  A home cocktail bar set up on a sideboard for a party, with bottles, bar
  tools, garnishes and a bucket of ice.
requests:
  - text: "something with alcohol in it"
    kind: "property"
    targets: ["gin", "tequila", "vodka"]
  - text: "a mixer other than the tonic?"
    kind: "negation"
    targets: []
    why: "The tonic water is the only mixer."
  - text: "something to measure the shots with"
    kind: "use"
    targets: ["jigger"]
  - text: "grab the Absolut"
    kind: "brand"
    targets: ["vodka"]
  - text: "gin or vodka, whichever's closer"
    kind: "alternative"
    targets: ["gin", "vodka"]
  - text: "ugh, this drink's way too warm"
    kind: "need"
    targets: ["ice"]
objects:
  - id: "gin"
    category: "bottle"
    brand: "tanqueray"
    contents: "gin"
    position: [-0.40, 0.55, 0.14]
  - id: "tequila"
    category: "bottle"
    brand: "patron"
    contents: "tequila"
    position: [-0.30, 0.57, 0.12]
  - id: "vodka"
    category: "bottle"
    brand: "absolut"
    contents: "vodka"
    position: [-0.20, 0.55, 0.14]
  - id: "tonic"
    category: "bottle"
    brand: "fever-tree"
    contents: "tonic water"
    position: [-0.10, 0.50, 0.10]
  - id: "jigger"
    category: "jigger"
    position: [0.05, 0.25, 0.03]
  - id: "shaker"
    category: "cocktail shaker"
    position: [0.15, 0.45, 0.11]
  - id: "muddler"
    category: "muddler"
    position: [0.20, 0.22, 0.02]
  - id: "limes"
    category: "bowl"
    contents: "lime wedges"
    position: [0.30, 0.35, 0.03]
  - id: "ice"
    category: "ice bucket"
    contents: "ice"
    position: [0.40, 0.55, 0.10]
  - id: "glass"
    category: "cocktail glass"
    state: "empty"
    position: [-0.05, 0.20, 0.07]
  - id: "barspoon"
    category: "bar spoon"
    position: [0.10, 0.15, 0.01]
  - id: "olives"
    category: "jar"
    contents: "olives"
    position: [0.35, 0.15, 0.05]
