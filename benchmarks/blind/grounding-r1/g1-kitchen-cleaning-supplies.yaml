name: g1-kitchen-cleaning-supplies
batch: grounding-r1
description: >-
  Cleaning things on the kitchen counter: a yellow sponge, a green scrub pad, a bottle of
  Dawn dish soap, a spray bottle of Windex, a spray bottle of Clorox bleach cleaner, a roll
  of Bounty paper towels, a dish towel, a pair of rubber gloves and a box of Cascade dishwasher
  pods.
requests:
- text: something to wipe the table
  targets: [sponge-1, bounty-1, dishtowel-1]
  kind: use
  why: the scrub pad is too abrasive for just wiping
- text: the Dawn
  targets: [dawn-1]
  kind: brand
- text: a spray bottle that isn't the Windex
  targets: [clorox-1]
  kind: negation
- text: a towel
  targets: [dishtowel-1, bounty-1]
  kind: category
  why: paper towels are commonly accepted as a towel
- text: I don't want to touch the bleach with bare hands
  targets: [gloves-1]
  kind: need
objects:
- id: sponge-1
  category: sponge
  position: [-0.486, 0.203, 0.04]
  color: yellow
- id: scrub-1
  category: scrub pad
  position: [-0.308, 0.172, 0.04]
  color: green
- id: dawn-1
  category: bottle
  position: [-0.143, 0.201, 0.12]
  brand: dawn
  contents: dish soap
- id: windex-1
  category: spray bottle
  position: [-0.013, 0.203, 0.04]
  brand: windex
  contents: glass cleaner
- id: clorox-1
  category: spray bottle
  position: [0.155, 0.194, 0.04]
  brand: clorox
  contents: bleach cleaner
- id: bounty-1
  category: paper towel
  position: [0.326, 0.179, 0.04]
  brand: bounty
  kind: roll
- id: dishtowel-1
  category: towel
  position: [0.486, 0.227, 0.04]
  kind: dish towel
- id: gloves-1
  category: gloves
  position: [-0.466, 0.43, 0.04]
  material: rubber
- id: cascade-1
  category: box
  position: [-0.312, 0.4, 0.07]
  brand: cascade
  contents: dishwasher pods
