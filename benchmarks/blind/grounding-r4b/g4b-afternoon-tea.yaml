name: g4b-afternoon-tea
batch: "grounding-r4b"
description: >
  A table set for afternoon tea. There is a teapot of hot Earl Grey, an empty
  white teacup, a blue teacup already filled with tea, a jug of milk, a sugar
  bowl of sugar cubes, a plate with two scones on it, a jar of Bonne Maman
  strawberry jam, a small pot of clotted cream, a teaspoon, a butter knife, a
  saucer of lemon slices, and a box of McVitie's digestive biscuits.
requests:
  - text: "Jam or cream, either, just pass one along."
    kind: alternative
    targets: [jar-1, pot-1]
  - text: "The cup you just poured for me, please."
    kind: reference
    targets: [cup-2]
    why: "The blue teacup is the one with tea in it."
  - text: "A teacup, not the one that's already full."
    kind: negation
    targets: [cup-1]
  - text: "Anything baked to go with my tea?"
    kind: category
    targets: [scone-1, scone-2, box-1]
    why: "Scones and digestive biscuits are baked goods."
  - text: "I fancy something tart."
    kind: property
    targets: [saucer-1]
    why: "Lemon is the sour thing on the table."
  - text: "What can I stir this with?"
    kind: use
    targets: [spoon-1]
  - text: "Would you pass the Bonne Maman?"
    kind: brand
    targets: [jar-1]
  - text: "Something to sweeten my tea that isn't sugar."
    kind: combined
    targets: []
    why: "The sugar cubes are the only sweetener; there is no honey or sweetener."
objects:
  - id: teapot-1
    category: teapot
    contents: earl grey tea
    state: hot
    position: [0.00, 0.50, 0.10]
  - id: cup-1
    category: teacup
    color: white
    state: empty
    position: [-0.25, 0.15, 0.04]
  - id: cup-2
    category: teacup
    color: blue
    contents: tea
    position: [0.25, 0.15, 0.04]
  - id: jug-1
    category: jug
    contents: milk
    position: [0.15, 0.40, 0.06]
  - id: bowl-1
    category: sugar bowl
    contents: sugar cubes
    position: [-0.15, 0.40, 0.04]
  - id: plate-1
    category: plate
    position: [0.00, 0.25, 0.01]
  - id: scone-1
    category: scone
    position: [-0.03, 0.25, 0.04]
    rests_on: plate-1
  - id: scone-2
    category: scone
    position: [0.03, 0.25, 0.04]
    rests_on: plate-1
  - id: jar-1
    category: jar
    contents: strawberry jam
    brand: bonne maman
    position: [-0.35, 0.35, 0.05]
  - id: pot-1
    category: pot
    contents: clotted cream
    size: small
    position: [-0.40, 0.20, 0.03]
  - id: spoon-1
    category: teaspoon
    position: [0.35, 0.10, 0.01]
  - id: knife-1
    category: butter knife
    position: [-0.10, 0.10, 0.01]
  - id: saucer-1
    category: saucer
    contents: lemon slices
    position: [0.40, 0.35, 0.01]
  - id: box-1
    category: box
    contents: digestive biscuits
    brand: "mcvitie's"
    position: [0.45, 0.55, 0.04]
