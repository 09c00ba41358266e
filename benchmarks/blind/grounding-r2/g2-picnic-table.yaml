name: "g2-picnic-table"
batch: "grounding-r2"
description: "We're at a wooden picnic table in the park. There's an empty wicker basket at the back left, a thermos of hot coffee, and two bottles of lemonade, one pink and one classic yellow. In front of those are a plastic container of green grapes, a sandwich wrapped in foil and a slice of watermelon. On the right: a bag of Lay's salted chips, a stack of paper napkins and a bottle of sunscreen."
requests:
  - text: "could I have some fruit?"
    kind: "category"
    targets: ["grapes-1", "melon-1"]
  - text: "I'd like something hot"
    kind: "property"
    targets: ["thermos-1"]
  - text: "pink lemonade or a coffee, either's fine"
    kind: "alternative"
    targets: ["lemon-pink", "thermos-1"]
  - text: "ugh, my fingers are all sticky from the watermelon"
    kind: "need"
    targets: ["napkins-1"]
  - text: "a cold beer would be nice"
    kind: "combined"
    targets: []
    why: "no beer on the table"
objects:
  - id: "basket-1"
    category: "basket"
    position: [-0.45, 0.55, 0.12]
    material: "wicker"
    state: "empty"
  - id: "thermos-1"
    category: "thermos"
    position: [-0.22, 0.55, 0.12]
    contents: "coffee"
    temperature: "hot"
  - id: "lemon-pink"
    category: "bottle"
    position: [-0.05, 0.55, 0.12]
    contents: "lemonade"
    color: "pink"
  - id: "lemon-reg"
    category: "bottle"
    position: [0.08, 0.55, 0.12]
    contents: "lemonade"
    color: "yellow"
  - id: "chips-1"
    category: "bag"
    position: [0.3, 0.4, 0.08]
    brand: "lay's"
    contents: "chips"
    flavor: "salted"
  - id: "grapes-1"
    category: "container"
    position: [-0.25, 0.25, 0.04]
    material: "plastic"
    contents: "grapes"
    color: "green"
  - id: "sandwich-1"
    category: "sandwich"
    position: [0.0, 0.25, 0.03]
    state: "wrapped"
    wrapping: "foil"
  - id: "melon-1"
    category: "watermelon"
    position: [0.18, 0.22, 0.03]
    state: "sliced"
  - id: "napkins-1"
    category: "napkin"
    position: [0.4, 0.2, 0.01]
    material: "paper"
    quantity: "stack"
  - id: "sunscreen-1"
    category: "bottle"
    position: [0.45, 0.6, 0.08]
    contents: "sunscreen"
