name: g8b-potting-bench
batch: "grounding-r8b"
description: >
  A potting bench with a trowel, a pair of Fiskars pruning shears, a green
  watering can full of water, a bag of Miracle-Gro potting soil, an empty
  terracotta pot, a plastic pot with a basil seedling in it, a packet of
  tomato seeds and a packet of sunflower seeds, a ball of twine, a spray
  bottle of insecticidal soap and a forgotten mug of cold tea.
requests:
  - text: "The roses are crawling with aphids, what've we got for that?"
    kind: use
    targets: [spray-1]
  - text: "Seeds, but not the tomatoes."
    kind: negation
    targets: [packet-2]
  - text: "A pot that hasn't got anything planted in it yet."
    kind: property
    targets: [pot-1]
  - text: "The Miracle-Gro, please, I'm repotting."
    kind: brand
    targets: [bag-1]
  - text: "The plastic pot, the one with the herb in."
    kind: combined
    targets: [pot-2]
  - text: "My tea, it's probably stone cold by now, but hand it over anyway."
    kind: reference
    targets: [mug-1]
  - text: "Pass me a gardening tool."
    kind: category
    targets: [trowel-1, pruners-1, can-1]
    why: The trowel and the shears are tools; a watering can counts for most gardeners.
objects:
  - id: trowel-1
    category: trowel
    position: [-0.45, 0.15, 0.02]
  - id: pruners-1
    category: pruning shears
    brand: fiskars
    position: [-0.35, 0.12, 0.02]
  - id: can-1
    category: watering can
    contents: water
    color: green
    position: [-0.20, 0.45, 0.15]
  - id: bag-1
    category: bag
    brand: miracle-gro
    contents: potting soil
    position: [0.00, 0.50, 0.15]
  - id: pot-1
    category: flower pot
    material: terracotta
    state: empty
    position: [0.15, 0.30, 0.07]
  - id: pot-2
    category: flower pot
    material: plastic
    contents: basil seedling
    position: [0.25, 0.30, 0.07]
  - id: packet-1
    category: seed packet
    contents: tomato seeds
    position: [0.05, 0.10, 0.005]
  - id: packet-2
    category: seed packet
    contents: sunflower seeds
    position: [0.12, 0.10, 0.005]
  - id: twine-1
    category: twine
    position: [0.35, 0.12, 0.04]
  - id: spray-1
    category: spray bottle
    contents: insecticidal soap
    position: [0.45, 0.40, 0.12]
  - id: mug-1
    category: mug
    contents: tea
    state: cold
    position: [0.55, 0.15, 0.05]
