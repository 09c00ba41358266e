name: g7b-party-snacks
batch: "grounding-r7b"
description: >
  A party snack table. There is a bowl of tortilla chips, a bowl of hot salsa, a
  bowl of guacamole and a bag of Cool Ranch Doritos. To drink there's a can of
  Pepsi, a can of Mountain Dew and an ice-cold bottle of Corona. A plate holds
  two cupcakes, and there's a stack of red plastic cups and a pile of napkins.
requests:
  - text: "Anything spicy out here?"
    kind: property
    targets: [bowl-2]
  - text: "Toss me a Mountain Dew."
    kind: brand
    targets: [can-2]
  - text: "Grab me a soda, would you?"
    kind: category
    targets: [can-1, can-2]
  - text: "A drink. Anything but the Pepsi."
    kind: negation
    targets: [can-2, bottle-1]
  - text: "A cupcake or some Doritos."
    kind: alternative
    targets: [cupcake-1, cupcake-2, bag-1]
  - text: "Those chips, the ones in the bowl, not the bag."
    kind: reference
    targets: [bowl-1]
  - text: "I've got salsa dribbling down my chin."
    kind: need
    targets: [napkin-1]
  - text: "Something alcoholic that isn't beer."
    kind: combined
    targets: []
    why: "The Corona is the only alcohol and it is beer."
objects:
  - id: bowl-1
    category: bowl
    contents: tortilla chips
    position: [-0.40, 0.30, 0.05]
  - id: bowl-2
    category: bowl
    contents: salsa
    flavor: hot
    position: [-0.28, 0.35, 0.04]
  - id: bowl-3
    category: bowl
    contents: guacamole
    position: [-0.16, 0.35, 0.04]
  - id: bag-1
    category: bag
    brand: doritos
    contents: chips
    flavor: cool ranch
    position: [-0.05, 0.25, 0.06]
  - id: can-1
    category: can
    brand: pepsi
    contents: cola
    position: [0.10, 0.40, 0.06]
  - id: can-2
    category: can
    brand: mountain dew
    contents: soda
    position: [0.17, 0.42, 0.06]
  - id: bottle-1
    category: bottle
    brand: corona
    contents: beer
    state: cold
    position: [0.25, 0.40, 0.11]
  - id: plate-1
    category: plate
    position: [0.35, 0.20, 0.01]
  - id: cupcake-1
    category: cupcake
    rests_on: plate-1
    position: [0.33, 0.20, 0.04]
  - id: cupcake-2
    category: cupcake
    rests_on: plate-1
    position: [0.38, 0.20, 0.04]
  - id: cup-1
    category: cup
    material: plastic
    color: red
    position: [0.50, 0.35, 0.10]
  - id: napkin-1
    category: napkin
    position: [0.52, 0.15, 0.01]
