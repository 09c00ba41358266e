name: g12a-potting-bench
batch: "grounding-r12a"
description: >
  A potting bench in the garden: a trowel, a pair of red Felco pruning shears,
  a green watering can full of water, an empty terracotta pot, a plastic pot
  with a tomato seedling in it, a bag of Miracle-Gro potting soil, a packet of
  basil seeds, a packet of sunflower seeds, a pair of gardening gloves, a ball
  of twine, a spray bottle of insecticidal soap and a bottle of Simply
  Lemonade.
requests:
  - text: "have we got any seeds out?"
    kind: category
    targets: [seeds-1, seeds-2]
  - text: "pass the Felcos, I'm going to deadhead the roses"
    kind: brand
    targets: [pruners-1]
  - text: "the aphids are all over the roses again"
    kind: need
    targets: [spray-1]
  - text: "a pot that doesn't already have something growing in it"
    kind: negation
    targets: [pot-1]
  - text: "that little seedling wants a bigger home, bring it over"
    kind: reference
    targets: [seedling-1]
  - text: "something to tie the tomato to its stake with"
    kind: use
    targets: [twine-1]
  - text: "hand me the trowel or the gloves, I'm about to dig"
    kind: alternative
    targets: [trowel-1, gloves-1]
  - text: "a packet of herb seeds, not the flowers"
    kind: combined
    targets: [seeds-1]
objects:
  - id: trowel-1
    category: trowel
    position: [-0.50, 0.20, 0.02]
  - id: pruners-1
    category: pruning shears
    brand: felco
    color: red
    position: [-0.35, 0.15, 0.015]
  - id: can-1
    category: watering can
    contents: water
    color: green
    position: [0.50, 0.50, 0.15]
  - id: pot-1
    category: flower pot
    material: terracotta
    state: empty
    position: [-0.15, 0.50, 0.08]
  - id: pot-2
    category: flower pot
    material: plastic
    position: [0.05, 0.50, 0.05]
  - id: seedling-1
    category: seedling
    kind: tomato
    in: pot-2
    position: [0.05, 0.50, 0.12]
  - id: soil-1
    category: bag
    brand: miracle-gro
    contents: potting soil
    position: [0.30, 0.60, 0.15]
  - id: seeds-1
    category: seed packet
    kind: basil
    position: [-0.10, 0.15, 0.003]
  - id: seeds-2
    category: seed packet
    kind: sunflower
    position: [-0.02, 0.15, 0.003]
  - id: gloves-1
    category: gardening gloves
    position: [0.15, 0.20, 0.01]
  - id: twine-1
    category: twine
    position: [0.25, 0.25, 0.04]
  - id: spray-1
    category: spray bottle
    contents: insecticidal soap
    position: [0.40, 0.25, 0.12]
  - id: lemonade-1
    category: bottle
    brand: simply lemonade
    contents: lemonade
    position: [0.55, 0.15, 0.12]
