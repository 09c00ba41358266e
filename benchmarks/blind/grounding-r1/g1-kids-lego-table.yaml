name: g1-kids-lego-table
batch: grounding-r1
description: >-
  Kids' table with Lego: a red Lego brick, a blue Lego brick, a yellow Lego brick, a Lego
  police officer minifigure, a green Lego baseplate with a white brick snapped onto it, an
  orange Lego brick separator, a box of Duplo, a teddy bear and a Hot Wheels toy car.
requests:
- text: a Lego brick that isn't red
  targets: [brick-blue, brick-yellow, brick-white]
  kind: negation
- text: the brick on the green plate
  targets: [brick-white]
  kind: reference
- text: something to pull these bricks apart
  targets: [separator-1]
  kind: use
- text: something soft to cuddle
  targets: [teddy-1]
  kind: property
- text: the Hot Wheels or the teddy
  targets: [car-1, teddy-1]
  kind: alternative
objects:
- id: brick-red
  category: brick
  position: [-0.45, 0.3, 0.01]
  brand: lego
  color: red
- id: brick-blue
  category: brick
  position: [-0.3, 0.25, 0.01]
  brand: lego
  color: blue
- id: brick-yellow
  category: brick
  position: [-0.38, 0.45, 0.01]
  brand: lego
  color: yellow
- id: minifig-1
  category: minifigure
  position: [-0.15, 0.3, 0.02]
  brand: lego
  kind: police officer
- id: baseplate-1
  category: baseplate
  position: [0.05, 0.5, 0.003]
  brand: lego
  color: green
- id: brick-white
  category: brick
  position: [0.05, 0.5, 0.016]
  rests_on: baseplate-1
  brand: lego
  color: white
- id: separator-1
  category: brick separator
  position: [0.25, 0.25, 0.01]
  brand: lego
  color: orange
- id: duplo-1
  category: box
  position: [0.35, 0.55, 0.08]
  brand: duplo
- id: teddy-1
  category: teddy bear
  position: [0.48, 0.3, 0.1]
  material: plush
- id: car-1
  category: toy car
  position: [0.05, 0.18, 0.015]
  brand: hot wheels
