name: g13a-dining-table
batch: "grounding-r13a"
description: >
  The dining table is set for dinner: a salt shaker, a pepper grinder, a
  bottle of Heinz ketchup, a bottle of Tabasco, a bowl of mashed potatoes, a
  bread basket with two rolls in it, a jug of water, a glass of red wine, a
  glass of water, a stack of paper napkins and a serving spoon.
requests:
  - text: "Any sauce going?"
    kind: category
    targets: [bottle-1, bottle-2]
  - text: "Is there anything spicy on the table?"
    kind: property
    targets: [bottle-2, grinder-1]
    why: "Tabasco is hot sauce; black pepper is peppery-hot too"
  - text: "Honestly, my food is completely bland."
    kind: need
    targets: [shaker-1, grinder-1, bottle-1, bottle-2]
    why: "any seasoning or condiment would help"
  - text: "Could I grab one of the rolls out of that basket?"
    kind: reference
    targets: [roll-1, roll-2]
  - text: "A glass, please — just not the one with the wine."
    kind: negation
    targets: [glass-2]
  - text: "Is there any French's? I'm after mustard."
    kind: brand
    targets: []
    why: "there is no mustard of any brand on the table"
  - text: "Water or wine, I'm easy."
    kind: alternative
    targets: [glass-1, glass-2, jug-1]
  - text: "Something to wipe my mouth with, please."
    kind: use
    targets: [napkin-1]
objects:
  - id: shaker-1
    category: salt shaker
    position: [-0.1, 0.45, 0.04]
  - id: grinder-1
    category: pepper grinder
    position: [-0.04, 0.46, 0.08]
  - id: bottle-1
    category: bottle
    brand: heinz
    contents: ketchup
    position: [0.08, 0.5, 0.1]
  - id: bottle-2
    category: bottle
    brand: tabasco
    contents: hot sauce
    position: [0.14, 0.48, 0.06]
  - id: bowl-1
    category: bowl
    contents: mashed potatoes
    position: [0.0, 0.62, 0.05]
  - id: basket-1
    category: bread basket
    position: [0.35, 0.6, 0.04]
  - id: roll-1
    category: bread roll
    position: [0.33, 0.6, 0.05]
    in: basket-1
  - id: roll-2
    category: bread roll
    position: [0.37, 0.61, 0.05]
    in: basket-1
  - id: jug-1
    category: jug
    contents: water
    position: [-0.35, 0.6, 0.11]
  - id: glass-1
    category: glass
    contents: red wine
    position: [0.3, 0.25, 0.08]
  - id: glass-2
    category: glass
    contents: water
    position: [-0.3, 0.25, 0.06]
  - id: napkin-1
    category: napkin
    material: paper
    position: [-0.5, 0.2, 0.01]
  - id: spoon-1
    category: serving spoon
    position: [0.05, 0.72, 0.01]
