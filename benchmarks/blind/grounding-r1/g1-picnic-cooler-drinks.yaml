name: g1-picnic-cooler-drinks
batch: grounding-r1
description: >-
  On the picnic table next to the cooler: an ice-cold can of Coke Zero, a warm can of grape
  Fanta, a cold glass bottle of San Pellegrino sparkling water, a plastic bottle of Evian
  still water at room temperature, a cold bottle of blue Gatorade, a thermos of hot coffee,
  a cold glass bottle of Heineken beer and a bottle opener.
requests:
- text: something fizzy
  targets: [cokezero-1, fanta-1, pellegrino-1, heineken-1]
  kind: property
- text: a cold drink in a bottle
  targets: [pellegrino-1, gatorade-1, heineken-1]
  kind: combined
- text: something hot
  targets: [thermos-1]
  kind: property
- text: water, but not the fizzy kind
  targets: [evian-1]
  kind: negation
- text: something to open the beer with
  targets: [opener-1]
  kind: use
objects:
- id: cokezero-1
  category: can
  position: [-0.461, 0.178, 0.06]
  brand: coke zero
  temperature: cold
- id: fanta-1
  category: can
  position: [-0.32, 0.18, 0.06]
  brand: fanta
  flavor: grape
  temperature: warm
- id: pellegrino-1
  category: bottle
  position: [-0.154, 0.183, 0.12]
  brand: san pellegrino
  contents: sparkling water
  material: glass
  temperature: cold
- id: evian-1
  category: bottle
  position: [-0.01, 0.225, 0.12]
  brand: evian
  contents: water
  kind: still
  material: plastic
  temperature: room temperature
- id: gatorade-1
  category: bottle
  position: [0.172, 0.225, 0.12]
  brand: gatorade
  color: blue
  temperature: cold
- id: thermos-1
  category: thermos
  position: [0.338, 0.214, 0.04]
  contents: coffee
  temperature: hot
- id: heineken-1
  category: bottle
  position: [0.473, 0.204, 0.12]
  brand: heineken
  contents: beer
  material: glass
  temperature: cold
- id: opener-1
  category: bottle opener
  position: [-0.476, 0.405, 0.04]
