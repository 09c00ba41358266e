name: "g2-kitchen-spices"
batch: "grounding-r2"
description: "Next to the stove: a jar of cinnamon, a jar of sweet paprika, a jar of chili flakes, a bottle of Tabasco, a bottle of Sriracha, a jar of McCormick oregano, a salt cellar, a pepper mill, a bottle of olive oil and a wooden spatula."
requests:
  - text: "something with a kick to it"
    kind: "property"
    targets: ["tabasco-1", "sriracha-1", "chili-1"]
    why: "sweet paprika and black pepper are mild"
  - text: "pass me the Tabasco"
    kind: "brand"
    targets: ["tabasco-1"]
  - text: "something to stir the onions with"
    kind: "use"
    targets: ["spatula-1"]
  - text: "a hot sauce that's not Tabasco"
    kind: "negation"
    targets: ["sriracha-1"]
  - text: "some garlic powder?"
    kind: "category"
    targets: []
    why: "no garlic powder here"
  - text: "salt or pepper"
    kind: "alternative"
    targets: ["salt-1", "pepper-1"]
objects:
  - id: "cinn-1"
    category: "jar"
    position: [-0.45, 0.42, 0.05]
    contents: "cinnamon"
  - id: "paprika-1"
    category: "jar"
    position: [-0.35, 0.42, 0.05]
    contents: "paprika"
    flavor: "sweet"
    color: "red"
  - id: "chili-1"
    category: "jar"
    position: [-0.25, 0.42, 0.05]
    contents: "chili flakes"
    color: "red"
  - id: "tabasco-1"
    category: "bottle"
    position: [-0.12, 0.42, 0.06]
    brand: "tabasco"
    contents: "hot sauce"
  - id: "sriracha-1"
    category: "bottle"
    position: [0.0, 0.42, 0.1]
    brand: "sriracha"
    contents: "hot sauce"
  - id: "oregano-1"
    category: "jar"
    position: [0.13, 0.42, 0.05]
    brand: "mccormick"
    contents: "oregano"
  - id: "salt-1"
    category: "salt cellar"
    position: [0.25, 0.25, 0.03]
  - id: "pepper-1"
    category: "pepper mill"
    position: [0.36, 0.25, 0.08]
  - id: "oil-1"
    category: "bottle"
    position: [0.45, 0.52, 0.14]
    contents: "olive oil"
  - id: "spatula-1"
    category: "spatula"
    position: [0.0, 0.15, 0.01]
    material: "wood"
