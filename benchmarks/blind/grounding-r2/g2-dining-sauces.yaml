name: "g2-dining-sauces"
batch: "grounding-r2"
description: "Diner-style table. On the left plate a pile of hot fries, on the middle plate a burger. Behind them a bottle of Heinz ketchup, a jar of Hellmann's mayo, a bottle of A1 steak sauce, a salt shaker and a napkin dispenser. On the right a glass of Coke with ice and a tall glass of strawberry milkshake."
requests:
  - text: "I've got ketchup all over my fingers"
    kind: "need"
    targets: ["napkins-1"]
  - text: "a cold drink that isn't fizzy"
    kind: "combined"
    targets: ["shake-1"]
  - text: "can you hand me what's on the plate on the left?"
    kind: "reference"
    targets: ["fries-1"]
  - text: "the Hellmann's"
    kind: "brand"
    targets: ["mayo-1"]
  - text: "some sauce for my burger"
    kind: "category"
    targets: ["ketchup-1", "mayo-1", "a1-1"]
    why: "mayo counts as a burger sauce; salt doesn't"
objects:
  - id: "fries-plate"
    category: "plate"
    position: [-0.3, 0.25, 0.01]
  - id: "fries-1"
    category: "fries"
    position: [-0.3, 0.25, 0.03]
    rests_on: "fries-plate"
    temperature: "hot"
  - id: "burger-plate"
    category: "plate"
    position: [0.02, 0.25, 0.01]
  - id: "burger-1"
    category: "burger"
    position: [0.02, 0.25, 0.05]
    rests_on: "burger-plate"
  - id: "ketchup-1"
    category: "bottle"
    position: [-0.3, 0.55, 0.1]
    brand: "heinz"
    contents: "ketchup"
  - id: "mayo-1"
    category: "jar"
    position: [-0.18, 0.55, 0.06]
    brand: "hellmann's"
    contents: "mayonnaise"
  - id: "a1-1"
    category: "bottle"
    position: [-0.06, 0.55, 0.08]
    brand: "a1"
    contents: "steak sauce"
  - id: "salt-1"
    category: "salt shaker"
    position: [0.06, 0.55, 0.05]
  - id: "napkins-1"
    category: "napkin dispenser"
    position: [0.2, 0.6, 0.08]
  - id: "coke-1"
    category: "glass"
    position: [0.3, 0.35, 0.08]
    brand: "coca-cola"
    contents: "cola"
    temperature: "cold"
    note: "with ice"
  - id: "shake-1"
    category: "glass"
    position: [0.43, 0.35, 0.1]
    contents: "milkshake"
    flavor: "strawberry"
    kind: "tall"
