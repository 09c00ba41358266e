name: g1-dining-table-after-dinner
batch: grounding-r1
description: >-
  The dining table after dinner: a dirty plate with leftover pasta on it, a clean white plate,
  a dirty fork, a clean knife, a glass half full of red wine, an empty water glass, a bottle
  of Barefoot red wine, a cloth napkin and a candle that is still lit.
requests:
- text: that plate needs washing, hand it over
  targets: [plate-1]
  kind: reference
  why: the plate that needs washing is the dirty one
- text: something to wipe my mouth
  targets: [napkin-1]
  kind: use
- text: a glass that isn't empty
  targets: [wineglass-1]
  kind: negation
- text: some dessert
  targets: []
  kind: category
- text: something hot
  targets: [candle-1]
  kind: property
  why: the lit candle is the only hot thing
objects:
- id: plate-1
  category: plate
  position: [-0.494, 0.228, 0.01]
  state: dirty
  contents: leftover pasta
- id: plate-2
  category: plate
  position: [-0.323, 0.184, 0.01]
  color: white
  state: clean
- id: fork-1
  category: fork
  position: [-0.151, 0.207, 0.01]
  state: dirty
- id: knife-1
  category: knife
  position: [0.006, 0.184, 0.01]
  state: clean
- id: wineglass-1
  category: glass
  position: [0.163, 0.197, 0.06]
  contents: red wine
  state: half full
- id: waterglass-1
  category: glass
  position: [0.307, 0.203, 0.06]
  state: empty
- id: barefoot-1
  category: bottle
  position: [0.465, 0.214, 0.12]
  brand: barefoot
  contents: red wine
- id: napkin-1
  category: napkin
  position: [-0.481, 0.384, 0.04]
  material: cloth
- id: candle-1
  category: candle
  position: [-0.315, 0.414, 0.04]
  state: lit
