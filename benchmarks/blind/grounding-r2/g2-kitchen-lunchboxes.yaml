name: "g2-kitchen-lunchboxes"
batch: "grounding-r2"
description: "Packing school lunches. Two open, empty lunchboxes, a blue one and a pink one, with a cheese stick and a bag of baby carrots in front of them. A peanut butter sandwich, a ham sandwich, two Juicy Juice boxes (apple and fruit punch), a bag of Goldfish crackers, and a thermos of hot soup."
requests:
  - text: "a sandwich without peanut butter, Max is allergic"
    kind: "negation"
    targets: ["ham-1"]
  - text: "we need a vegetable in here somewhere"
    kind: "category"
    targets: ["carrots-1"]
  - text: "an apple juice or a cheese stick"
    kind: "alternative"
    targets: ["jj-apple", "cheese-1"]
  - text: "something hot"
    kind: "property"
    targets: ["thermos-1"]
  - text: "oh, and the Goldfish"
    kind: "brand"
    targets: ["goldfish-1"]
  - text: "the lunchbox right behind the cheese stick"
    kind: "reference"
    targets: ["lb-blue"]
objects:
  - id: "lb-blue"
    category: "lunchbox"
    position: [-0.4, 0.45, 0.05]
    color: "blue"
    state: "empty"
  - id: "lb-pink"
    category: "lunchbox"
    position: [-0.15, 0.45, 0.05]
    color: "pink"
    state: "empty"
  - id: "cheese-1"
    category: "cheese stick"
    position: [-0.4, 0.2, 0.01]
  - id: "carrots-1"
    category: "bag"
    position: [-0.2, 0.2, 0.03]
    contents: "baby carrots"
  - id: "pbj-1"
    category: "sandwich"
    position: [0.05, 0.22, 0.02]
    kind: "peanut butter"
  - id: "ham-1"
    category: "sandwich"
    position: [0.2, 0.22, 0.02]
    kind: "ham"
  - id: "jj-apple"
    category: "juice box"
    position: [0.34, 0.22, 0.05]
    brand: "juicy juice"
    flavor: "apple"
  - id: "jj-punch"
    category: "juice box"
    position: [0.45, 0.22, 0.05]
    brand: "juicy juice"
    flavor: "fruit punch"
  - id: "goldfish-1"
    category: "bag"
    position: [0.1, 0.5, 0.04]
    brand: "goldfish"
    contents: "crackers"
  - id: "thermos-1"
    category: "thermos"
    position: [0.35, 0.55, 0.1]
    contents: "soup"
    temperature: "hot"
