name: "g3b-bbq-side-table"
batch: "grounding-r3b"
description: >
  A folding side table next to a backyard grill, covered in sauces, tools and a
  couple of cold drinks for whoever is cooking.
requests:
  - text: "gimme something to flip these with, they're sticking"
    kind: "use"
    targets: ["spatula", "tongs"]
    why: "Burgers can be turned with either the spatula or the tongs."
  - text: "where's the Heinz gone"
    kind: "brand"
    targets: ["ketchup"]
  - text: "anything cold on there?"
    kind: "property"
    targets: ["corona", "lacroix"]
  - text: "a sauce that isn't ketchup, please"
    kind: "negation"
    targets: ["bbqsauce", "mustard"]
  - text: "ugh, the coals went out again"
    kind: "need"
    targets: ["lighter"]
  - text: "those are still raw, the ones on the plate, bring 'em over"
    kind: "reference"
    targets: ["patties"]
objects:
  - id: "tongs"
    category: "tongs"
    material: "metal"
    position: [-0.35, 0.20, 0.02]
  - id: "spatula"
    category: "spatula"
    position: [-0.25, 0.18, 0.02]
  - id: "ketchup"
    category: "bottle"
    brand: "heinz"
    contents: "ketchup"
    position: [-0.10, 0.45, 0.10]
  - id: "bbqsauce"
    category: "bottle"
    brand: "sweet baby ray's"
    contents: "barbecue sauce"
    position: [0.00, 0.48, 0.10]
  - id: "mustard"
    category: "bottle"
    brand: "french's"
    contents: "mustard"
    position: [0.10, 0.46, 0.09]
  - id: "patties"
    category: "plate"
    contents: "raw burger patties"
    state: "raw"
    position: [0.00, 0.25, 0.02]
  - id: "buns"
    category: "bag"
    contents: "burger buns"
    position: [0.25, 0.30, 0.05]
  - id: "lighter"
    category: "lighter"
    position: [-0.20, 0.35, 0.01]
  - id: "papertowels"
    category: "paper towel roll"
    position: [0.35, 0.50, 0.12]
  - id: "corona"
    category: "bottle"
    brand: "corona"
    contents: "beer"
    state: "cold"
    position: [0.30, 0.15, 0.11]
  - id: "lacroix"
    category: "can"
    brand: "lacroix"
    contents: "sparkling water"
    state: "cold"
    position: [0.38, 0.20, 0.06]
  - id: "meatthermo"
    category: "meat thermometer"
    position: [-0.30, 0.50, 0.01]
