name: g1-garage-painting-bench
batch: grounding-r1
description: >-
  Garage bench set up for painting the fence: an open can of white Behr paint with a wooden
  stir stick resting across the top of it, a closed can of brown wood stain, a two-inch paintbrush,
  a paint roller, a paint tray, a roll of blue painter's tape, a flathead screwdriver, an
  old rag and a pair of work gloves.
requests:
- text: something to pry the lid off the stain can
  targets: [screwdriver-1]
  kind: use
- text: the can that isn't open
  targets: [stain-1]
  kind: negation
- text: that thing lying across the paint can
  targets: [stick-1]
  kind: reference
- text: something to wipe up this drip
  targets: [rag-1]
  kind: use
- text: the Behr
  targets: [behr-1]
  kind: brand
objects:
- id: behr-1
  category: can
  position: [-0.35, 0.45, 0.09]
  brand: behr
  contents: paint
  color: white
  state: open
- id: stick-1
  category: stir stick
  position: [-0.35, 0.45, 0.185]
  rests_on: behr-1
  material: wood
- id: stain-1
  category: can
  position: [-0.1, 0.5, 0.09]
  contents: wood stain
  color: brown
  state: closed
- id: brush-1
  category: paintbrush
  position: [0.1, 0.2, 0.015]
  width: two-inch
- id: roller-1
  category: paint roller
  position: [0.3, 0.25, 0.03]
- id: tray-1
  category: paint tray
  position: [0.3, 0.5, 0.02]
- id: tape-1
  category: tape
  position: [0.1, 0.55, 0.025]
  kind: painter's
  color: blue
- id: screwdriver-1
  category: screwdriver
  position: [-0.15, 0.2, 0.01]
  kind: flathead
- id: rag-1
  category: rag
  position: [0.48, 0.35, 0.01]
  state: old
- id: gloves-1
  category: gloves
  position: [-0.45, 0.15, 0.01]
  kind: work
