name: g6a-potting-bench
batch: "grounding-r6a"
description: >
  A potting bench with a hand trowel, Fiskars pruning shears, a green
  watering can full of water, a bag of Miracle-Gro potting soil, an empty
  terracotta pot, a second terracotta pot with a basil plant in it, a packet
  of tomato seeds, a pair of gardening gloves, a spray bottle of water, a
  bottle of Miracle-Gro liquid plant food and a ball of twine.
requests:
  - text: The Miracle-Gro, please.
    kind: brand
    targets: [bag-1, bottle-2]
    why: Both the potting soil and the plant food are Miracle-Gro.
  - text: This basil is looking really thirsty.
    kind: need
    targets: [can-1, bottle-1]
    why: The watering can and the spray bottle both hold water.
  - text: I need to dig a little hole for these seedlings.
    kind: use
    targets: [trowel-1]
  - text: The Miracle-Gro that isn't soil.
    kind: combined
    targets: [bottle-2]
  - text: That basil plant, can you bring it over?
    kind: reference
    targets: [plant-1]
  - text: Is there a ripe tomato I could put in my sandwich?
    kind: category
    targets: []
    why: There are only tomato seeds, no tomatoes.
  - text: A pot with nothing growing in it.
    kind: negation
    targets: [pot-1]
  - text: Twine or gloves, either one.
    kind: alternative
    targets: [twine-1, gloves-1]
objects:
  - id: trowel-1
    category: trowel
    position: [-0.5, 0.2, 0.02]
  - id: pruners-1
    category: pruning shears
    brand: fiskars
    position: [-0.4, 0.15, 0.015]
  - id: can-1
    category: watering can
    contents: water
    color: green
    position: [-0.3, 0.5, 0.15]
  - id: bag-1
    category: bag
    brand: miracle-gro
    contents: potting soil
    position: [-0.1, 0.55, 0.15]
  - id: pot-1
    category: flower pot
    material: terracotta
    state: empty
    position: [0.1, 0.35, 0.07]
  - id: pot-2
    category: flower pot
    material: terracotta
    position: [0.25, 0.35, 0.07]
  - id: plant-1
    category: basil plant
    position: [0.25, 0.35, 0.15]
    in: pot-2
  - id: packet-1
    category: seed packet
    contents: tomato seeds
    position: [0.35, 0.15, 0.003]
  - id: gloves-1
    category: gloves
    kind: gardening
    position: [0.0, 0.15, 0.01]
  - id: bottle-1
    category: spray bottle
    contents: water
    position: [0.45, 0.45, 0.1]
  - id: bottle-2
    category: bottle
    brand: miracle-gro
    contents: liquid plant food
    position: [0.55, 0.5, 0.1]
  - id: twine-1
    category: twine
    position: [0.5, 0.2, 0.04]
