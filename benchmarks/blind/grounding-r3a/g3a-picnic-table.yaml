name: "g3a-picnic-table"
batch: "grounding-r3a"
description: >
  A picnic table in a park. A cooler holds a can of Coca-Cola, a can of Sprite
  and a bottle of water. On the table there is also a jug of lemonade, a ham
  sandwich, a bag of Lay's chips, a plate of watermelon slices, a bottle of
  Banana Boat sunscreen, a can of OFF! bug spray and a stack of paper napkins.
requests:
  - text: "grab me a soda?"
    kind: "category"
    targets: ["coke-1", "sprite-1"]
  - text: "the mosquitoes are eating me alive out here"
    kind: "need"
    targets: ["bugspray-1"]
  - text: "something fizzy that isn't a cola"
    kind: "combined"
    targets: ["sprite-1"]
  - text: "is there anything sugar-free to drink?"
    kind: "property"
    targets: ["water-1"]
  - text: "toss me the Lay's"
    kind: "brand"
    targets: ["chips-1"]
  - text: "a drink that doesn't come in a can, please"
    kind: "negation"
    targets: ["water-1", "lemonade-1"]
objects:
  - id: "cooler-1"
    category: "cooler"
    position: [-0.5, 0.5, 0.2]
  - id: "coke-1"
    category: "can"
    brand: "coca-cola"
    in: "cooler-1"
    position: [-0.55, 0.5, 0.1]
  - id: "sprite-1"
    category: "can"
    brand: "sprite"
    in: "cooler-1"
    position: [-0.48, 0.52, 0.1]
  - id: "water-1"
    category: "bottle"
    contents: "water"
    in: "cooler-1"
    position: [-0.45, 0.45, 0.12]
  - id: "lemonade-1"
    category: "jug"
    contents: "lemonade"
    position: [-0.15, 0.6, 0.12]
  - id: "sandwich-1"
    category: "sandwich"
    kind: "ham"
    position: [0.0, 0.2, 0.03]
  - id: "chips-1"
    category: "bag"
    brand: "lay's"
    contents: "chips"
    position: [0.2, 0.3, 0.05]
  - id: "plate-1"
    category: "plate"
    contents: "watermelon slices"
    position: [0.15, 0.55, 0.03]
  - id: "sunscreen-1"
    category: "bottle"
    brand: "banana boat"
    contents: "sunscreen"
    position: [0.45, 0.2, 0.07]
  - id: "bugspray-1"
    category: "can"
    brand: "off!"
    contents: "bug spray"
    position: [0.55, 0.3, 0.08]
  - id: "napkins-1"
    category: "napkins"
    material: "paper"
    position: [0.35, 0.6, 0.02]
