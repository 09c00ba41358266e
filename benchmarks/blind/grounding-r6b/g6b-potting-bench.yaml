name: g6b-potting-bench
batch: "grounding-r6b"
description: >
  The potting bench in the shed has a hand trowel, a pair of Fiskars pruning
  shears, a watering can full of water, a bag of Miracle-Gro potting soil, a
  packet of tomato seeds, a packet of basil seeds, an empty terracotta pot, a
  plastic pot with a basil seedling in it, a pair of green gardening gloves, a
  spray bottle of neem oil, a ball of twine and a thermos of coffee.
requests:
  - text: "Something to dig a little hole for this bulb."
    kind: use
    targets: [trowel-1]
  - text: "Can you pass the Miracle-Gro?"
    kind: brand
    targets: [bag-1]
  - text: "The seeds, but not the tomatoes."
    kind: negation
    targets: [packet-2]
  - text: "These seedlings are looking really parched."
    kind: need
    targets: [can-1]
  - text: "Which of these is made of clay?"
    kind: property
    targets: [pot-1]
  - text: "Hand me a cutting tool."
    kind: category
    targets: [shears-1]
  - text: "The hose or the sprinkler, whichever's closer."
    kind: alternative
    targets: []
    why: There is neither a hose nor a sprinkler; only a watering can.
  - text: "A pot that's already got something growing in it."
    kind: combined
    targets: [pot-2]
objects:
  - id: trowel-1
    category: trowel
    position: [-0.45, 0.15, 0.02]
  - id: shears-1
    category: pruning shears
    brand: fiskars
    position: [-0.35, 0.10, 0.02]
  - id: can-1
    category: watering can
    contents: water
    position: [-0.50, 0.50, 0.15]
  - id: bag-1
    category: bag
    brand: miracle-gro
    contents: potting soil
    position: [-0.20, 0.55, 0.15]
  - id: packet-1
    category: seed packet
    contents: tomato seeds
    position: [-0.10, 0.12, 0.00]
  - id: packet-2
    category: seed packet
    contents: basil seeds
    position: [-0.04, 0.12, 0.00]
  - id: pot-1
    category: pot
    material: terracotta
    state: empty
    position: [0.08, 0.35, 0.07]
  - id: pot-2
    category: pot
    material: plastic
    position: [0.20, 0.35, 0.06]
  - id: seedling-1
    category: seedling
    kind: basil
    in: pot-2
    position: [0.20, 0.35, 0.12]
  - id: gloves-1
    category: gardening gloves
    color: green
    position: [0.30, 0.12, 0.01]
  - id: bottle-1
    category: spray bottle
    contents: neem oil
    position: [0.40, 0.45, 0.12]
  - id: twine-1
    category: twine
    kind: ball
    position: [0.45, 0.20, 0.04]
  - id: thermos-1
    category: thermos
    contents: coffee
    position: [0.55, 0.40, 0.13]
