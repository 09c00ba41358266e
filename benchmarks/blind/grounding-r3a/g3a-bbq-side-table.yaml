name: "g3a-bbq-side-table"
batch: "grounding-r3a"
description: >
  A side table next to the grill with a pair of tongs, a spatula, a bottle of
  Heinz ketchup, a bottle of French's mustard, a bottle of Sweet Baby Ray's
  barbecue sauce, a bag of hamburger buns, a plate of raw burger patties, a
  plate of cooked hot dogs, a meat thermometer, a roll of aluminum foil, a
  grill lighter and a cold can of Coors beer.
requests:
  - text: "a condiment, just not the ketchup"
    kind: "negation"
    targets: ["mustard-1", "bbqsauce-1"]
  - text: "got something I can wrap the leftovers in?"
    kind: "use"
    targets: ["foil-1"]
  - text: "I need to check if the burgers are cooked through"
    kind: "need"
    targets: ["thermometer-1"]
  - text: "Heinz please"
    kind: "brand"
    targets: ["ketchup-1"]
  - text: "a cold drink, the one with alcohol"
    kind: "combined"
    targets: ["beer-1"]
  - text: "tongs or the spatula, whichever's free"
    kind: "alternative"
    targets: ["tongs-1", "spatula-1"]
objects:
  - id: "tongs-1"
    category: "tongs"
    position: [-0.45, 0.15, 0.02]
  - id: "spatula-1"
    category: "spatula"
    position: [-0.35, 0.2, 0.015]
  - id: "ketchup-1"
    category: "bottle"
    brand: "heinz"
    contents: "ketchup"
    position: [-0.15, 0.5, 0.1]
  - id: "mustard-1"
    category: "bottle"
    brand: "french's"
    contents: "mustard"
    position: [-0.05, 0.52, 0.1]
  - id: "bbqsauce-1"
    category: "bottle"
    brand: "sweet baby ray's"
    contents: "barbecue sauce"
    position: [0.05, 0.5, 0.1]
  - id: "buns-1"
    category: "bag"
    contents: "hamburger buns"
    position: [0.3, 0.55, 0.06]
  - id: "plate-1"
    category: "plate"
    contents: "raw burger patties"
    position: [0.0, 0.25, 0.02]
  - id: "plate-2"
    category: "plate"
    contents: "hot dogs"
    state: "cooked"
    position: [0.2, 0.25, 0.02]
  - id: "thermometer-1"
    category: "meat thermometer"
    position: [0.4, 0.15, 0.01]
  - id: "foil-1"
    category: "aluminum foil"
    position: [0.45, 0.4, 0.03]
  - id: "lighter-1"
    category: "grill lighter"
    position: [-0.25, 0.45, 0.02]
  - id: "beer-1"
    category: "can"
    brand: "coors"
    contents: "beer"
    state: "cold"
    position: [0.5, 0.6, 0.06]
