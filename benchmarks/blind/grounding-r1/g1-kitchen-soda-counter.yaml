name: g1-kitchen-soda-counter
batch: grounding-r1
description: >-
  On the kitchen counter there is an ice-cold can of Coke, a can of Pepsi, a can of orange
  Fanta, a plastic bottle of still water, a green apple and a ripe yellow banana. Near the
  front sits a wooden cutting board with a small paring knife lying on it.
requests:
- text: grab me a soft drink
  targets: [coke-1, pepsi-1, fanta-1]
  kind: category
  why: sodas only; still water is not usually called a soft drink
- text: something with caffeine
  targets: [coke-1, pepsi-1]
  kind: property
- text: anything to drink except the Pepsi
  targets: [coke-1, fanta-1, water-1]
  kind: negation
- text: a cold cola
  targets: [coke-1]
  kind: combined
  why: only the Coke is described as cold
- text: the thing lying on the cutting board
  targets: [knife-1]
  kind: reference
objects:
- id: coke-1
  category: can
  position: [-0.45, 0.4, 0.06]
  brand: coke
  temperature: cold
- id: pepsi-1
  category: can
  position: [-0.3, 0.42, 0.06]
  brand: pepsi
- id: fanta-1
  category: can
  position: [-0.15, 0.45, 0.06]
  brand: fanta
  flavor: orange
- id: water-1
  category: bottle
  position: [0.02, 0.5, 0.12]
  contents: water
  material: plastic
  kind: still
- id: apple-1
  category: apple
  position: [0.2, 0.45, 0.04]
  color: green
- id: banana-1
  category: banana
  position: [0.38, 0.42, 0.02]
  state: ripe
  color: yellow
- id: board-1
  category: cutting board
  position: [0.15, 0.18, 0.01]
  material: wood
- id: knife-1
  category: knife
  position: [0.15, 0.18, 0.025]
  rests_on: board-1
  size: small
  kind: paring
