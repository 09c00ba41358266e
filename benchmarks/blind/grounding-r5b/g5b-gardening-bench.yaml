name: g5b-gardening-bench
batch: "grounding-r5b"
description: >
  A potting bench with a pair of green-handled pruning shears, a hand
  trowel, a watering can half full of water, a bag of Miracle-Gro potting
  soil, a packet of tomato seeds, a packet of basil seeds, a terracotta pot
  with a small basil plant growing in it, an empty plastic pot, a pair of
  gardening gloves, a spray bottle of neem oil, a ball of twine, and a
  bottle of Gatorade.
requests:
  - text: "One of the pots, the plastic one with nothing in it."
    kind: combined
    targets: [pot-2]
  - text: "Chuck me the Gatorade."
    kind: brand
    targets: [bottle-2]
  - text: "Is anything here made of clay?"
    kind: property
    targets: [pot-1]
    why: "Terracotta is fired clay."
  - text: "The aphids are all over my roses again."
    kind: need
    targets: [bottle-1]
    why: "Neem oil is the pest spray."
  - text: "Seeds, but not the tomato ones."
    kind: negation
    targets: [packet-2]
  - text: "That little basil, bring it here so I can repot it."
    kind: reference
    targets: [plant-1]
  - text: "Something to tie the tomato vines to the stakes."
    kind: use
    targets: [twine-1]
  - text: "Trowel or shears, I'm not picky."
    kind: alternative
    targets: [trowel-1, shears-1]
objects:
  - id: shears-1
    category: pruning shears
    color: green
    position: [-0.40, 0.20, 0.02]
  - id: trowel-1
    category: trowel
    position: [-0.25, 0.15, 0.02]
  - id: can-1
    category: watering can
    contents: water
    state: half full
    position: [0.40, 0.55, 0.15]
  - id: bag-1
    category: bag
    contents: potting soil
    brand: miracle-gro
    position: [-0.30, 0.60, 0.15]
  - id: packet-1
    category: seed packet
    contents: tomato seeds
    position: [0.00, 0.15, 0.005]
  - id: packet-2
    category: seed packet
    contents: basil seeds
    position: [0.08, 0.16, 0.005]
  - id: pot-1
    category: pot
    material: terracotta
    position: [0.10, 0.45, 0.07]
  - id: plant-1
    category: plant
    kind: basil
    size: small
    position: [0.10, 0.45, 0.15]
    in: pot-1
  - id: pot-2
    category: pot
    material: plastic
    state: empty
    position: [0.25, 0.40, 0.06]
  - id: gloves-1
    category: gloves
    kind: gardening
    position: [-0.10, 0.35, 0.02]
  - id: bottle-1
    category: spray bottle
    contents: neem oil
    position: [0.30, 0.20, 0.10]
  - id: twine-1
    category: twine
    position: [-0.05, 0.55, 0.04]
  - id: bottle-2
    category: bottle
    contents: sports drink
    brand: gatorade
    position: [0.45, 0.25, 0.11]
