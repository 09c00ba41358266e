name: "g3b-gym-bench"
batch: "grounding-r3b"
description: >
  A gym bag has been tipped out onto a locker-room bench after a workout.
requests:
  - text: "where'd my AirPods go"
    kind: "brand"
    targets: ["airpods"]
  - text: "i smell awful lol, help"
    kind: "need"
    targets: ["deodorant"]
  - text: "anything with protein in it?"
    kind: "property"
    targets: ["shaker"]
  - text: "a drink but not the protein one"
    kind: "negation"
    targets: ["water", "gatorade"]
  - text: "that thing I was skipping with earlier, can you pack it"
    kind: "reference"
    targets: ["rope"]
  - text: "something quick to eat for energy, that isn't the banana"
    kind: "combined"
    targets: ["gel"]
objects:
  - id: "shaker"
    category: "shaker bottle"
    contents: "protein shake"
    flavor: "chocolate"
    position: [-0.40, 0.25, 0.10]
  - id: "water"
    category: "water bottle"
    contents: "water"
    position: [-0.30, 0.30, 0.11]
  - id: "gatorade"
    category: "bottle"
    brand: "gatorade"
    contents: "sports drink"
    flavor: "cool blue"
    position: [-0.20, 0.28, 0.11]
  - id: "towel"
    category: "towel"
    color: "white"
    position: [0.00, 0.30, 0.03]
  - id: "deodorant"
    category: "can"
    brand: "axe"
    contents: "deodorant"
    position: [0.15, 0.22, 0.08]
  - id: "airpods"
    category: "earbuds case"
    brand: "airpods"
    position: [0.25, 0.20, 0.02]
  - id: "gloves"
    category: "lifting gloves"
    position: [0.35, 0.30, 0.02]
  - id: "rope"
    category: "jump rope"
    position: [0.45, 0.25, 0.02]
  - id: "padlock"
    category: "padlock"
    position: [-0.10, 0.18, 0.02]
  - id: "banana"
    category: "banana"
    position: [0.05, 0.15, 0.02]
  - id: "gel"
    category: "packet"
    brand: "gu"
    contents: "energy gel"
    position: [-0.05, 0.22, 0.01]
  - id: "band"
    category: "resistance band"
    color: "red"
    position: [0.30, 0.15, 0.01]
