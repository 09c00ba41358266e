name: g4b-gardening-bench
batch: "grounding-r4b"
description: >
  A potting bench in the garden shed. There is a trowel, a pair of Fiskars
  pruning shears, green gardening gloves, a full watering can, an empty
  terracotta flower pot, a plastic pot holding a tomato seedling, a bag of
  Miracle-Gro potting soil, a packet of basil seeds, a packet of sunflower
  seeds, a ball of twine, a spray bottle of neem oil, and a bottle of drinking
  water.
requests:
  - text: "Something to dig a little hole for these bulbs."
    kind: use
    targets: [trowel-1]
  - text: "Where'd the Fiskars go?"
    kind: brand
    targets: [shears-1]
  - text: "These tomato stems keep flopping over, I have to tie them to the stake."
    kind: need
    targets: [twine-1]
  - text: "Hand me whatever's got water in it."
    kind: property
    targets: [can-1, bottle-2]
  - text: "Seeds, but not the basil."
    kind: negation
    targets: [packet-2]
  - text: "That little seedling, can you pass it over?"
    kind: reference
    targets: [plant-1]
  - text: "An empty pot, and not a plastic one."
    kind: combined
    targets: [pot-1]
  - text: "Gloves or the trowel, whichever's nearer."
    kind: alternative
    targets: [gloves-1, trowel-1]
objects:
  - id: trowel-1
    category: trowel
    position: [-0.40, 0.15, 0.02]
  - id: shears-1
    category: pruning shears
    brand: fiskars
    position: [-0.25, 0.10, 0.02]
  - id: gloves-1
    category: gardening gloves
    color: green
    position: [-0.10, 0.12, 0.01]
  - id: can-1
    category: watering can
    contents: water
    state: full
    position: [0.45, 0.50, 0.15]
  - id: pot-1
    category: flower pot
    material: terracotta
    state: empty
    position: [0.10, 0.45, 0.07]
  - id: pot-2
    category: flower pot
    material: plastic
    position: [0.25, 0.40, 0.06]
  - id: plant-1
    category: seedling
    kind: tomato
    position: [0.25, 0.40, 0.12]
    in: pot-2
  - id: bag-1
    category: bag
    contents: potting soil
    brand: miracle-gro
    position: [-0.35, 0.55, 0.15]
  - id: packet-1
    category: seed packet
    kind: basil
    position: [0.05, 0.15, 0.00]
  - id: packet-2
    category: seed packet
    kind: sunflower
    position: [0.12, 0.18, 0.00]
  - id: twine-1
    category: twine
    position: [0.30, 0.15, 0.04]
  - id: bottle-1
    category: spray bottle
    contents: neem oil
    position: [-0.05, 0.50, 0.10]
  - id: bottle-2
    category: bottle
    contents: water
    position: [0.50, 0.20, 0.10]
