name: "g2-camping-cookout"
batch: "grounding-r2"
description: "Camping table by the fire: a cast-iron skillet still hot from the fire, a pack of raw hot dogs, a bag of hot dog buns, a yellow squeeze bottle of French's mustard, a bottle of Heinz ketchup, tongs, a cold can of Coors beer, a can of Coca-Cola, a jug of water and a roll of aluminum foil."
requests:
  - text: "a condiment for my hot dog"
    kind: "category"
    targets: ["mustard-1", "ketchup-1"]
  - text: "something with alcohol in it"
    kind: "property"
    targets: ["coors-1"]
  - text: "something to flip the hot dogs"
    kind: "use"
    targets: ["tongs-1"]
  - text: "a drink that isn't beer"
    kind: "negation"
    targets: ["coke-1", "jug-1"]
  - text: "a Coke or a beer"
    kind: "alternative"
    targets: ["coke-1", "coors-1"]
objects:
  - id: "skillet-1"
    category: "skillet"
    position: [-0.4, 0.45, 0.03]
    material: "cast iron"
    temperature: "hot"
  - id: "hotdogs-1"
    category: "pack"
    position: [-0.15, 0.45, 0.02]
    contents: "hot dogs"
    state: "raw"
  - id: "buns-1"
    category: "bag"
    position: [0.08, 0.52, 0.05]
    contents: "hot dog buns"
  - id: "mustard-1"
    category: "bottle"
    position: [0.25, 0.3, 0.09]
    brand: "french's"
    contents: "mustard"
    color: "yellow"
    kind: "squeeze"
  - id: "ketchup-1"
    category: "bottle"
    position: [0.35, 0.3, 0.1]
    brand: "heinz"
    contents: "ketchup"
    color: "red"
  - id: "tongs-1"
    category: "tongs"
    position: [-0.15, 0.2, 0.01]
  - id: "coors-1"
    category: "can"
    position: [0.45, 0.5, 0.06]
    brand: "coors"
    contents: "beer"
    temperature: "cold"
  - id: "coke-1"
    category: "can"
    position: [0.45, 0.63, 0.06]
    brand: "coca-cola"
    contents: "cola"
  - id: "jug-1"
    category: "jug"
    position: [-0.45, 0.2, 0.12]
    contents: "water"
  - id: "foil-1"
    category: "foil"
    position: [0.05, 0.2, 0.02]
    kind: "roll"
    material: "aluminum"
