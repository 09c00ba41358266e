name: g13b-grill-table
batch: "grounding-r13b"
description: >
  A table next to the grill holds a bottle of Sweet Baby Ray's barbecue sauce,
  a bottle of French's yellow mustard, a squeeze bottle of ketchup, metal
  tongs, a spatula, a basting brush, a plate of raw burger patties, a pack of
  hot dog buns, a lighter, and a cooler holding two cans of Bud Light and a
  can of Coke.
requests:
  - text: "Grab me a beer out of the cooler."
    kind: category
    targets: [can-1, can-2]
  - text: "Toss me the Sweet Baby Ray's."
    kind: brand
    targets: [bottle-1]
  - text: "The coals just won't catch."
    kind: need
    targets: [lighter-1]
  - text: "Something to flip the burgers with."
    kind: use
    targets: [spatula-1, tongs-1]
    why: "Tongs can turn a patty as well as a spatula."
  - text: "A condiment that isn't ketchup."
    kind: negation
    targets: [bottle-1, bottle-2]
  - text: "Got anything spicy?"
    kind: property
    targets: []
    why: "No hot sauce or chili; yellow mustard and barbecue sauce are mild."
  - text: "A cold drink with no alcohol."
    kind: combined
    targets: [can-3]
  - text: "Hamburger buns or hot dog buns, either one."
    kind: alternative
    targets: [buns-1]
objects:
  - id: bottle-1
    category: bottle
    brand: "sweet baby ray's"
    contents: barbecue sauce
    position: [-0.45, 0.30, 0.10]
  - id: bottle-2
    category: bottle
    brand: "french's"
    contents: mustard
    color: yellow
    position: [-0.35, 0.32, 0.10]
  - id: bottle-3
    category: squeeze bottle
    contents: ketchup
    position: [-0.25, 0.30, 0.10]
  - id: tongs-1
    category: tongs
    material: metal
    position: [-0.10, 0.10, 0.01]
  - id: spatula-1
    category: spatula
    position: [0.00, 0.10, 0.01]
  - id: brush-1
    category: basting brush
    position: [0.10, 0.10, 0.01]
  - id: plate-1
    category: plate
    contents: burger patties
    state: raw
    position: [0.05, 0.40, 0.02]
  - id: buns-1
    category: pack
    contents: hot dog buns
    position: [0.25, 0.40, 0.04]
  - id: lighter-1
    category: lighter
    position: [0.30, 0.10, 0.01]
  - id: cooler-1
    category: cooler
    position: [0.50, 0.50, 0.20]
  - id: can-1
    category: can
    brand: bud light
    contents: beer
    state: cold
    position: [0.48, 0.50, 0.10]
    in: cooler-1
  - id: can-2
    category: can
    brand: bud light
    contents: beer
    state: cold
    position: [0.52, 0.50, 0.10]
    in: cooler-1
  - id: can-3
    category: can
    brand: coca-cola
    contents: cola
    state: cold
    position: [0.50, 0.55, 0.10]
    in: cooler-1
