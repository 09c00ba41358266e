name: g10b-potting-bench
batch: "grounding-r10b"
description: >
  A garden potting bench with a trowel, red pruning shears, a green watering
  can full of water, a bag of Miracle-Gro potting soil, an empty terracotta
  pot, a pot with a basil plant in it that is starting to wilt, a packet of
  tomato seeds, a packet of sunflower seeds, a ball of twine, a spray bottle of
  neem oil and a small basket holding two ripe tomatoes.
requests:
  - text: "The basil's looking really droopy."
    kind: need
    targets: [can-1]
    why: it needs watering; the neem oil is a pest treatment, not water.
  - text: "Pass the Miracle-Gro."
    kind: brand
    targets: [bag-1]
  - text: "Where are the seeds?"
    kind: category
    targets: [packet-1, packet-2]
  - text: "Seeds for the veggie patch, not the flowers."
    kind: combined
    targets: [packet-1]
  - text: "Something to tie this tomato plant to its stake."
    kind: use
    targets: [twine-1]
  - text: "That empty pot — hand it to me, I'll repot this."
    kind: reference
    targets: [pot-1]
  - text: "The trowel or the shears, I'm not fussed."
    kind: alternative
    targets: [trowel-1, shears-1]
  - text: "Anything ripe?"
    kind: property
    targets: [tomato-1, tomato-2]
objects:
  - id: trowel-1
    category: trowel
    position: [-0.45, 0.15, 0.02]
  - id: shears-1
    category: pruning shears
    color: red
    position: [-0.35, 0.10, 0.02]
  - id: can-1
    category: watering can
    contents: water
    color: green
    position: [-0.40, 0.50, 0.15]
  - id: bag-1
    category: bag
    brand: "miracle-gro"
    contents: potting soil
    position: [0.45, 0.55, 0.15]
  - id: pot-1
    category: flower pot
    material: terracotta
    state: empty
    position: [-0.10, 0.35, 0.07]
  - id: pot-2
    category: flower pot
    position: [0.05, 0.35, 0.07]
  - id: plant-1
    category: plant
    kind: basil
    state: wilting
    position: [0.05, 0.35, 0.18]
    in: pot-2
  - id: packet-1
    category: seed packet
    kind: tomato
    position: [0.15, 0.10, 0.003]
  - id: packet-2
    category: seed packet
    kind: sunflower
    position: [0.22, 0.12, 0.003]
  - id: twine-1
    category: twine
    position: [0.30, 0.25, 0.04]
  - id: spray-1
    category: spray bottle
    contents: neem oil
    position: [-0.20, 0.55, 0.12]
  - id: basket-1
    category: basket
    position: [0.35, 0.40, 0.05]
  - id: tomato-1
    category: tomato
    state: ripe
    position: [0.33, 0.40, 0.05]
    in: basket-1
  - id: tomato-2
    category: tomato
    state: ripe
    position: [0.37, 0.41, 0.05]
    in: basket-1
