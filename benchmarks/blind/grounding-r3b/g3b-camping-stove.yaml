name: "g3b-camping-stove"
batch: "grounding-r3b"
description: >
  A folding camp table at dusk with a lit gas stove and a pot of water coming
  to the boil, surrounded by the evening's supplies.
requests:
  - text: "it's getting dark, I can barely see the pot"
    kind: "need"
    targets: ["headlamp"]
  - text: "something to get the beans open"
    kind: "use"
    targets: ["canopener", "knife"]
    why: "A Swiss army knife has a can opener on it."
  - text: "careful, that's hot - the pot on the stove, can you lift it off?"
    kind: "reference"
    targets: ["pot"]
  - text: "pass the Nescafé"
    kind: "brand"
    targets: ["coffee"]
  - text: "any food left?"
    kind: "category"
    targets: ["noodles", "beans", "marshmallows"]
    why: "Instant coffee is a drink, not food."
  - text: "something sweet"
    kind: "property"
    targets: ["marshmallows"]
objects:
  - id: "stove"
    category: "camping stove"
    state: "lit"
    position: [0.00, 0.45, 0.05]
  - id: "pot"
    category: "pot"
    contents: "boiling water"
    state: "hot"
    rests_on: "stove"
    position: [0.00, 0.45, 0.15]
  - id: "knife"
    category: "pocket knife"
    kind: "swiss army knife"
    position: [-0.15, 0.20, 0.01]
  - id: "matches"
    category: "matchbox"
    position: [-0.25, 0.30, 0.01]
  - id: "mug"
    category: "mug"
    material: "enamel"
    state: "empty"
    position: [0.20, 0.25, 0.05]
  - id: "noodles"
    category: "cup"
    brand: "cup noodles"
    contents: "instant noodles"
    position: [0.30, 0.35, 0.05]
  - id: "beans"
    category: "can"
    brand: "heinz"
    contents: "baked beans"
    position: [0.35, 0.50, 0.06]
  - id: "canopener"
    category: "can opener"
    position: [0.25, 0.15, 0.01]
  - id: "spork"
    category: "spork"
    position: [0.12, 0.18, 0.01]
  - id: "headlamp"
    category: "headlamp"
    position: [-0.35, 0.20, 0.02]
  - id: "marshmallows"
    category: "bag"
    contents: "marshmallows"
    position: [-0.35, 0.45, 0.04]
  - id: "coffee"
    category: "jar"
    brand: "nescafe"
    contents: "instant coffee"
    position: [-0.10, 0.25, 0.06]
