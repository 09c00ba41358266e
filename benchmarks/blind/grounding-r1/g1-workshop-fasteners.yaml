name: g1-workshop-fasteners
batch: grounding-r1
description: >-
  A workbench with a yellow cordless DeWalt drill, a cardboard box of wood screws, a glass
  jar full of nails, a tub of wall anchors, a hammer, a Phillips screwdriver, a tape measure,
  a spirit level and a flat carpenter's pencil.
requests:
- text: something to drive these nails in
  targets: [hammer-1]
  kind: use
- text: something to make a hole in the wall
  targets: [drill-1]
  kind: use
- text: something to tighten a screw
  targets: [screwdriver-1, drill-1]
  kind: use
  why: a cordless drill also drives screws
- text: that jar, the one full of nails
  targets: [nails-1]
  kind: reference
- text: something to mark where to drill
  targets: [pencil-1]
  kind: use
objects:
- id: drill-1
  category: drill
  position: [-0.489, 0.19, 0.04]
  brand: dewalt
  color: yellow
  kind: cordless
- id: screws-1
  category: box
  position: [-0.301, 0.191, 0.07]
  contents: wood screws
  material: cardboard
- id: nails-1
  category: jar
  position: [-0.17, 0.199, 0.06]
  contents: nails
  material: glass
  state: full
- id: anchors-1
  category: tub
  position: [-0.016, 0.203, 0.04]
  contents: wall anchors
- id: hammer-1
  category: hammer
  position: [0.145, 0.22, 0.04]
- id: screwdriver-1
  category: screwdriver
  position: [0.339, 0.19, 0.04]
  kind: phillips
- id: tapemeasure-1
  category: tape measure
  position: [0.468, 0.191, 0.04]
- id: level-1
  category: spirit level
  position: [-0.475, 0.417, 0.04]
- id: pencil-1
  category: pencil
  position: [-0.304, 0.39, 0.01]
  kind: carpenter
