name: "g3a-kids-table"
batch: "grounding-r3a"
description: >
  A low kids' table with a Capri Sun fruit punch pouch, a pink sippy cup of
  milk, a bag of Goldfish crackers, an applesauce pouch, a blue tub of
  Play-Doh, a yellow tub of Play-Doh, a teddy bear, a picture book, a red toy
  car and a pack of baby wipes.
requests:
  - text: "she's got jam all over her hands again"
    kind: "need"
    targets: ["wipes-1"]
  - text: "is there a snack for the little one?"
    kind: "category"
    targets: ["goldfish-1", "applesauce-1"]
  - text: "the Play-Doh, not the blue one"
    kind: "negation"
    targets: ["playdoh-2"]
  - text: "the bear or the car, he'll take either honestly"
    kind: "alternative"
    targets: ["teddy-1", "car-1"]
  - text: "something soft for her to cuddle"
    kind: "property"
    targets: ["teddy-1"]
  - text: "can you give him back that pink cup he had earlier"
    kind: "reference"
    targets: ["sippy-1"]
objects:
  - id: "caprisun-1"
    category: "juice pouch"
    brand: "capri sun"
    flavor: "fruit punch"
    position: [-0.35, 0.2, 0.05]
  - id: "sippy-1"
    category: "sippy cup"
    contents: "milk"
    color: "pink"
    position: [-0.25, 0.35, 0.06]
  - id: "goldfish-1"
    category: "bag"
    brand: "goldfish"
    contents: "crackers"
    position: [-0.05, 0.4, 0.05]
  - id: "applesauce-1"
    category: "applesauce pouch"
    position: [0.05, 0.2, 0.03]
  - id: "playdoh-1"
    category: "tub"
    brand: "play-doh"
    color: "blue"
    position: [0.2, 0.3, 0.03]
  - id: "playdoh-2"
    category: "tub"
    brand: "play-doh"
    color: "yellow"
    position: [0.28, 0.32, 0.03]
  - id: "teddy-1"
    category: "teddy bear"
    position: [0.4, 0.5, 0.1]
  - id: "book-1"
    category: "picture book"
    position: [-0.15, 0.55, 0.01]
  - id: "car-1"
    category: "toy car"
    color: "red"
    rests_on: "book-1"
    position: [-0.15, 0.55, 0.035]
  - id: "wipes-1"
    category: "baby wipes"
    position: [0.35, 0.15, 0.03]
