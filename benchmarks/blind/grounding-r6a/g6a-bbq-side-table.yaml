name: g6a-bbq-side-table
batch: "grounding-r6a"
description: >
  A side table next to the grill with a pair of tongs, a spatula, a bottle of
  Heinz ketchup, a bottle of French's mustard, a bottle of Tabasco, a plate
  of raw burger patties, a plate of grilled hot dogs, a bag of hamburger
  buns, a bowl of coleslaw, a bottle of Corona, a can of Arizona iced tea, a
  meat thermometer and a roll of paper towels.
requests:
  - text: Something with a bit of heat to it.
    kind: property
    targets: [bottle-3]
    why: Tabasco is the hot sauce; the mustard is mild.
  - text: These burgers look done, but I'm honestly not sure.
    kind: need
    targets: [thermometer-1]
  - text: Hand me whatever you'd use to flip burgers.
    kind: use
    targets: [spatula-1, tongs-1]
    why: A spatula is best, but tongs can flip a patty too.
  - text: Pass a condiment.
    kind: category
    targets: [bottle-1, bottle-2, bottle-3]
  - text: Any sauce but the ketchup.
    kind: negation
    targets: [bottle-2, bottle-3]
  - text: Those hot dogs look ready, pass me that plate.
    kind: reference
    targets: [plate-2]
  - text: Ketchup or mustard for my hot dog, whichever's handy.
    kind: alternative
    targets: [bottle-1, bottle-2]
  - text: A drink with caffeine and no alcohol.
    kind: combined
    targets: [can-1]
    why: Arizona iced tea has caffeine; Corona is beer.
objects:
  - id: tongs-1
    category: tongs
    position: [-0.5, 0.2, 0.01]
  - id: spatula-1
    category: spatula
    position: [-0.42, 0.15, 0.01]
  - id: bottle-1
    category: bottle
    brand: heinz
    contents: ketchup
    position: [-0.25, 0.45, 0.1]
  - id: bottle-2
    category: bottle
    brand: french's
    contents: mustard
    position: [-0.18, 0.45, 0.1]
  - id: bottle-3
    category: bottle
    brand: tabasco
    contents: hot sauce
    position: [-0.12, 0.42, 0.05]
  - id: plate-1
    category: plate
    contents: burger patties
    state: raw
    position: [0.0, 0.25, 0.02]
  - id: plate-2
    category: plate
    contents: hot dogs
    state: grilled
    position: [0.2, 0.25, 0.02]
  - id: bag-1
    category: bag
    contents: hamburger buns
    position: [0.1, 0.5, 0.06]
  - id: bowl-1
    category: bowl
    contents: coleslaw
    position: [0.3, 0.45, 0.05]
  - id: bottle-4
    category: bottle
    brand: corona
    contents: beer
    position: [0.45, 0.5, 0.11]
  - id: can-1
    category: can
    brand: arizona
    contents: iced tea
    position: [0.5, 0.35, 0.07]
  - id: thermometer-1
    category: meat thermometer
    position: [0.4, 0.15, 0.01]
  - id: roll-1
    category: paper towels
    position: [-0.3, 0.6, 0.13]
