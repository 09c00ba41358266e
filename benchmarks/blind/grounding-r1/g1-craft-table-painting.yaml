name: g1-craft-table-painting
batch: grounding-r1
description: >-
  Craft table set up for painting: a tube of red acrylic paint, a tube of blue acrylic paint,
  a tube of white acrylic paint, a wide flat brush, a thin round brush, a jar of dirty rinse
  water, a roll of paper towels, a plastic palette and a blank canvas.
requests:
- text: a paint that isn't red
  targets: [paint-blue, paint-white]
  kind: negation
- text: the thin brush
  targets: [brush-2]
  kind: combined
- text: something to wipe the brush on
  targets: [papertowel-1]
  kind: use
- text: I want to mix some purple
  targets: [paint-red, paint-blue]
  kind: need
- text: a tube of green paint
  targets: []
  kind: combined
  why: there is no green paint, only red, blue and white
objects:
- id: paint-red
  category: tube
  position: [-0.5, 0.198, 0.02]
  contents: acrylic paint
  color: red
- id: paint-blue
  category: tube
  position: [-0.323, 0.206, 0.02]
  contents: acrylic paint
  color: blue
- id: paint-white
  category: tube
  position: [-0.176, 0.18, 0.02]
  contents: acrylic paint
  color: white
- id: brush-1
  category: paintbrush
  position: [0.006, 0.214, 0.04]
  width: wide
  shape: flat
- id: brush-2
  category: paintbrush
  position: [0.177, 0.186, 0.04]
  width: thin
  shape: round
- id: jar-1
  category: jar
  position: [0.329, 0.205, 0.06]
  contents: rinse water
  state: dirty
- id: papertowel-1
  category: paper towel
  position: [0.476, 0.222, 0.04]
  kind: roll
- id: palette-1
  category: palette
  position: [-0.485, 0.383, 0.04]
  material: plastic
- id: canvas-1
  category: canvas
  position: [-0.301, 0.395, 0.04]
  state: blank
