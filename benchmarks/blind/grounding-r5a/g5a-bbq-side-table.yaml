name: g5a-bbq-side-table
batch: "grounding-r5a"
description: >
  Beside the grill is a side table with metal tongs, a spatula, a basting
  brush, a bottle of Heinz ketchup, a bottle of French's yellow mustard, a
  bottle of Sweet Baby Ray's barbecue sauce, a plate with two raw burger
  patties on it, a bag of hot dog buns, a long BIC lighter, a bottle of Bud
  Light, a can of lime LaCroix, and a red oven mitt.
requests:
  - text: "These burgers need flipping, what can I use?"
    kind: use
    targets: [spatula-1, tongs-1]
  - text: "Squirt of Sweet Baby Ray's on mine."
    kind: brand
    targets: [bottle-3]
  - text: "The grill just won't catch."
    kind: need
    targets: [lighter-1]
  - text: "Anything with alcohol in it over there?"
    kind: property
    targets: [bottle-4]
  - text: "Grab me a condiment, any of them."
    kind: category
    targets: [bottle-1, bottle-2, bottle-3]
  - text: "Any sauce except the ketchup."
    kind: negation
    targets: [bottle-2, bottle-3]
    why: Mustard and barbecue sauce both count as sauces here.
  - text: "That plate's got the raw meat on it, bring it over to the grill."
    kind: reference
    targets: [plate-1]
  - text: "Something fizzy that won't get me drunk."
    kind: combined
    targets: [can-1]
objects:
  - id: tongs-1
    category: tongs
    material: metal
    position: [-0.50, 0.20, 0.01]
  - id: spatula-1
    category: spatula
    position: [-0.40, 0.15, 0.01]
  - id: brush-1
    category: basting brush
    position: [-0.30, 0.18, 0.01]
  - id: bottle-1
    category: bottle
    brand: heinz
    contents: ketchup
    position: [-0.20, 0.50, 0.10]
  - id: bottle-2
    category: bottle
    brand: french's
    contents: yellow mustard
    position: [-0.12, 0.52, 0.10]
  - id: bottle-3
    category: bottle
    brand: sweet baby ray's
    contents: barbecue sauce
    position: [-0.04, 0.54, 0.11]
  - id: plate-1
    category: plate
    position: [0.10, 0.30, 0.01]
  - id: patty-1
    category: burger patty
    state: raw
    rests_on: plate-1
    position: [0.07, 0.30, 0.02]
  - id: patty-2
    category: burger patty
    state: raw
    rests_on: plate-1
    position: [0.13, 0.30, 0.02]
  - id: buns-1
    category: bag
    contents: hot dog buns
    position: [0.30, 0.50, 0.05]
  - id: lighter-1
    category: lighter
    brand: bic
    kind: long
    position: [0.25, 0.15, 0.01]
  - id: bottle-4
    category: bottle
    brand: bud light
    contents: beer
    position: [0.42, 0.40, 0.11]
  - id: can-1
    category: can
    brand: lacroix
    flavor: lime
    contents: sparkling water
    position: [0.50, 0.35, 0.06]
  - id: mitt-1
    category: oven mitt
    color: red
    position: [0.45, 0.12, 0.02]
