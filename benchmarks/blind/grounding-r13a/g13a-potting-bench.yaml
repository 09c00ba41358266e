name: g13a-potting-bench
batch: "grounding-r13a"
description: >
  A potting bench in the greenhouse with a hand trowel, a pair of Felco
  pruning shears, a green watering can half full of water, a bag of
  Miracle-Gro potting soil, an empty terracotta pot, a plastic pot with a
  basil plant in it, a packet of tomato seeds, a packet of sunflower seeds, a
  pair of gardening gloves, a spray bottle of water and a ball of twine.
requests:
  - text: "Grab me some seeds."
    kind: category
    targets: [packet-1, packet-2]
  - text: "Pass me the Felcos."
    kind: brand
    targets: [shears-1]
  - text: "Seeds, though not the tomatoes."
    kind: negation
    targets: [packet-2]
  - text: "I want to dig a little hole for this seedling."
    kind: use
    targets: [trowel-1]
  - text: "This basil's looking really droopy."
    kind: need
    targets: [can-1, bottle-1]
    why: "it needs water; both the watering can and the spray bottle hold water"
  - text: "Anything green on the bench?"
    kind: property
    targets: [can-1, basil-1]
  - text: "An empty pot, not the plastic one."
    kind: combined
    targets: [pot-1]
  - text: "Bring me the plant in that plastic pot."
    kind: reference
    targets: [basil-1]
objects:
  - id: trowel-1
    category: trowel
    position: [-0.5, 0.2, 0.02]
  - id: shears-1
    category: pruning shears
    brand: felco
    position: [-0.35, 0.15, 0.02]
  - id: can-1
    category: watering can
    color: green
    contents: water
    position: [0.45, 0.6, 0.15]
  - id: bag-1
    category: bag
    brand: miracle-gro
    contents: potting soil
    position: [-0.4, 0.65, 0.15]
  - id: pot-1
    category: pot
    material: terracotta
    state: empty
    position: [-0.1, 0.5, 0.07]
  - id: pot-2
    category: pot
    material: plastic
    position: [0.1, 0.45, 0.06]
  - id: basil-1
    category: basil plant
    position: [0.1, 0.45, 0.15]
    in: pot-2
  - id: packet-1
    category: packet
    contents: tomato seeds
    position: [0.0, 0.2, 0.005]
  - id: packet-2
    category: packet
    contents: sunflower seeds
    position: [0.08, 0.2, 0.005]
  - id: gloves-1
    category: gardening gloves
    position: [0.3, 0.2, 0.02]
  - id: bottle-1
    category: spray bottle
    contents: water
    position: [0.3, 0.4, 0.1]
  - id: twine-1
    category: twine
    position: [-0.2, 0.3, 0.03]
