name: g4b-bbq-side-table
batch: "grounding-r4b"
description: >
  A side table next to the barbecue. There are metal tongs, a spatula, a bottle
  of Heinz ketchup, a bottle of French's mustard, a bottle of Tabasco hot
  sauce, a plate with two raw burger patties on it, a bag of burger buns, a can
  of Bud Light, a bottle of Corona, a can of orange Fanta, a grill lighter, and
  a meat thermometer.
requests:
  - text: "Anything spicy?"
    kind: property
    targets: [bottle-3]
    why: "Tabasco is the hot sauce; ketchup and yellow mustard are mild."
  - text: "Pass me a condiment."
    kind: category
    targets: [bottle-1, bottle-2, bottle-3]
  - text: "I want to be sure these burgers are cooked through in the middle."
    kind: need
    targets: [thermometer-1]
  - text: "Something to flip the patties over."
    kind: use
    targets: [spatula-1, tongs-1]
    why: "A spatula is the usual tool; tongs also turn patties."
  - text: "A beer, but not the Bud Light."
    kind: negation
    targets: [bottle-4]
  - text: "A Corona or a Fanta, I'll take either."
    kind: alternative
    targets: [bottle-4, can-2]
  - text: "A canned drink without alcohol for my nephew."
    kind: combined
    targets: [can-2]
  - text: "Those burgers, bring them over, the grill's ready."
    kind: reference
    targets: [patty-1, patty-2]
objects:
  - id: tongs-1
    category: tongs
    material: metal
    position: [-0.40, 0.15, 0.01]
  - id: spatula-1
    category: spatula
    position: [-0.30, 0.12, 0.01]
  - id: bottle-1
    category: bottle
    contents: ketchup
    brand: heinz
    position: [-0.15, 0.50, 0.10]
  - id: bottle-2
    category: bottle
    contents: mustard
    brand: "french's"
    position: [-0.05, 0.52, 0.10]
  - id: bottle-3
    category: bottle
    contents: hot sauce
    brand: tabasco
    position: [0.05, 0.50, 0.06]
  - id: plate-1
    category: plate
    position: [0.00, 0.25, 0.01]
  - id: patty-1
    category: burger patty
    state: raw
    position: [-0.04, 0.25, 0.02]
    rests_on: plate-1
  - id: patty-2
    category: burger patty
    state: raw
    position: [0.04, 0.25, 0.02]
    rests_on: plate-1
  - id: bag-1
    category: bag
    contents: burger buns
    position: [0.30, 0.45, 0.06]
  - id: can-1
    category: can
    contents: beer
    brand: bud light
    position: [0.40, 0.20, 0.06]
  - id: bottle-4
    category: bottle
    contents: beer
    brand: corona
    position: [0.48, 0.25, 0.11]
  - id: can-2
    category: can
    contents: orange soda
    brand: fanta
    position: [0.45, 0.10, 0.06]
  - id: lighter-1
    category: grill lighter
    position: [0.20, 0.10, 0.01]
  - id: thermometer-1
    category: meat thermometer
    position: [0.15, 0.15, 0.01]
