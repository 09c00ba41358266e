name: g14a-potting-bench
batch: "grounding-r14a"
description: >
  On the potting bench there is an empty terracotta pot and a plastic pot with
  a basil seedling in it, a bag of Miracle-Gro potting soil and a green
  watering can full of water. There is a trowel, a pair of Fiskars pruning
  shears, gardening gloves, a packet of tomato seeds and a packet of sunflower
  seeds, a spray bottle of neem oil, a ball of twine and a bottle of Dasani.
requests:
  - text: "The aphids are all over the roses again."
    kind: need
    targets: [bottle-1]
  - text: "A hose or the watering can, this pot's bone dry"
    kind: alternative
    targets: [can-1]
  - text: "Something to dig a little hole with"
    kind: use
    targets: [trowel-1]
  - text: "Have we got any seeds?"
    kind: category
    targets: [packet-1, packet-2]
  - text: "The shears or the trowel, either will do."
    kind: alternative
    targets: [shears-1, trowel-1]
  - text: "A pot that doesn't have anything in it yet"
    kind: negation
    targets: [pot-1]
  - text: "That little herb I just repotted, take it to the window."
    kind: reference
    targets: [plant-1]
  - text: "Some water I can drink, not the stuff for the plants"
    kind: combined
    targets: [bottle-2]
objects:
  - id: pot-1
    category: pot
    material: terracotta
    state: empty
    position: [-0.40, 0.40, 0.08]
  - id: pot-2
    category: pot
    material: plastic
    position: [-0.25, 0.40, 0.06]
  - id: plant-1
    category: plant
    kind: basil
    position: [-0.25, 0.40, 0.14]
    in: pot-2
  - id: bag-1
    category: bag
    brand: miracle-gro
    contents: potting soil
    position: [-0.05, 0.55, 0.15]
  - id: can-1
    category: watering can
    color: green
    contents: water
    position: [0.15, 0.55, 0.15]
  - id: trowel-1
    category: trowel
    position: [-0.15, 0.15, 0.01]
  - id: shears-1
    category: pruning shears
    brand: fiskars
    position: [0.00, 0.15, 0.02]
  - id: gloves-1
    category: gloves
    kind: gardening
    position: [0.10, 0.20, 0.02]
  - id: packet-1
    category: seed packet
    contents: tomato seeds
    position: [0.20, 0.15, 0.00]
  - id: packet-2
    category: seed packet
    contents: sunflower seeds
    position: [0.26, 0.15, 0.00]
  - id: bottle-1
    category: spray bottle
    contents: neem oil
    position: [0.35, 0.40, 0.10]
  - id: twine-1
    category: twine
    position: [0.40, 0.20, 0.03]
  - id: bottle-2
    category: bottle
    brand: dasani
    contents: water
    position: [0.45, 0.35, 0.11]
