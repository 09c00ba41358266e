name: g6b-picnic-blanket
batch: "grounding-r6b"
description: >
  Spread on a picnic blanket: a cooler holding a can of Pepsi, a can of Diet
  Pepsi and a can of Bud Light; a bottle of Evian water; a bag of Lay's chips;
  a tub of hummus; a bag of baby carrots; a sandwich wrapped in foil; a bowl of
  strawberries; a bottle of Banana Boat sunscreen; a can of OFF! bug spray; and
  a frisbee.
requests:
  - text: "Toss me the Off, would you?"
    kind: brand
    targets: [can-4]
  - text: "I can feel my shoulders starting to burn."
    kind: need
    targets: [bottle-2]
  - text: "Is there any fruit?"
    kind: category
    targets: [bowl-1]
    why: Banana Boat is sunscreen, not fruit.
  - text: "Grab me a soda, and not a diet one."
    kind: negation
    targets: [can-1]
  - text: "I want something crunchy."
    kind: property
    targets: [bag-1, bag-2]
  - text: "Where's the thing we were tossing back and forth earlier?"
    kind: reference
    targets: [frisbee-1]
  - text: "Is there something to open the wine with?"
    kind: use
    targets: []
    why: There is no corkscrew, and no wine either.
  - text: "Either the water or a Diet Pepsi."
    kind: alternative
    targets: [bottle-1, can-2]
objects:
  - id: cooler-1
    category: cooler
    position: [-0.50, 0.50, 0.18]
  - id: can-1
    category: can
    brand: pepsi
    contents: cola
    in: cooler-1
    position: [-0.55, 0.48, 0.10]
  - id: can-2
    category: can
    brand: pepsi
    product: diet pepsi
    contents: diet cola
    in: cooler-1
    position: [-0.50, 0.50, 0.10]
  - id: can-3
    category: can
    brand: bud light
    contents: beer
    in: cooler-1
    position: [-0.45, 0.52, 0.10]
  - id: bottle-1
    category: bottle
    brand: evian
    contents: water
    position: [-0.25, 0.30, 0.12]
  - id: bag-1
    category: bag
    brand: "lay's"
    contents: chips
    position: [-0.05, 0.40, 0.08]
  - id: tub-1
    category: tub
    contents: hummus
    position: [0.08, 0.25, 0.03]
  - id: bag-2
    category: bag
    contents: baby carrots
    position: [0.16, 0.30, 0.03]
  - id: sandwich-1
    category: sandwich
    wrapping: foil
    position: [0.25, 0.15, 0.03]
  - id: bowl-1
    category: bowl
    contents: strawberries
    position: [0.30, 0.45, 0.05]
  - id: bottle-2
    category: bottle
    brand: banana boat
    contents: sunscreen
    position: [0.45, 0.20, 0.08]
  - id: can-4
    category: can
    brand: "off!"
    contents: bug spray
    position: [0.52, 0.30, 0.09]
  - id: frisbee-1
    category: frisbee
    position: [0.60, 0.60, 0.01]
