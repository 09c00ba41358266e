name: g1-workshop-bench-tools
batch: grounding-r1
description: >-
  Workshop bench with a yellow Stanley tape measure, a flathead screwdriver with a red handle,
  a Phillips screwdriver with a black handle, a claw hammer, a can of WD-40, a roll of grey
  duct tape, a box cutter and a pair of pliers.
requests:
- text: the hinge on this door keeps squeaking
  targets: [wd40-1]
  kind: need
- text: a screwdriver that isn't the flathead
  targets: [screwdriver-2]
  kind: negation
- text: something sharp
  targets: [cutter-1]
  kind: property
- text: the Stanley
  targets: [tapemeasure-1]
  kind: brand
- text: a wrench
  targets: []
  kind: category
  why: pliers are not a wrench; there is no wrench
objects:
- id: tapemeasure-1
  category: tape measure
  position: [-0.491, 0.229, 0.04]
  brand: stanley
  color: yellow
- id: screwdriver-1
  category: screwdriver
  position: [-0.337, 0.217, 0.04]
  kind: flathead
  handle_color: red
- id: screwdriver-2
  category: screwdriver
  position: [-0.17, 0.223, 0.04]
  kind: phillips
  handle_color: black
- id: hammer-1
  category: hammer
  position: [0.01, 0.182, 0.04]
  kind: claw
- id: wd40-1
  category: can
  position: [0.166, 0.215, 0.06]
  brand: wd-40
- id: ducttape-1
  category: tape
  position: [0.325, 0.199, 0.03]
  kind: duct
  color: grey
- id: cutter-1
  category: box cutter
  position: [0.468, 0.199, 0.04]
- id: pliers-1
  category: pliers
  position: [-0.489, 0.413, 0.04]
