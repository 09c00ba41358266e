name: g11b-potting-bench
batch: "grounding-r11b"
description: >
  A potting bench in the garden with a trowel, a pair of Fiskars pruning
  shears, green gardening gloves, a full watering can, a bag of Miracle-Gro
  potting soil, an empty terracotta pot, a plastic pot with a basil plant in
  it, a packet of tomato seeds, a packet of sunflower seeds, a ball of twine,
  and a cold glass of lemonade.
requests:
  - text: "Got something to tie the tomato stems to the stake with?"
    kind: use
    targets: [twine-1]
  - text: "This basil is looking really droopy and dry."
    kind: need
    targets: [can-1]
  - text: "Seeds, but not the sunflowers."
    kind: negation
    targets: [packet-1]
  - text: "I'll plant it in that empty one, pass it over."
    kind: reference
    targets: [pot-1]
  - text: "Anything cold? It's boiling out here."
    kind: property
    targets: [glass-1]
  - text: "Could you grab the Fiskars for me?"
    kind: brand
    targets: [pruners-1]
  - text: "Can I get one of the pots?"
    kind: category
    targets: [pot-1, pot-2]
  - text: "A plant that's already growing and that I could cook with."
    kind: combined
    targets: [pot-2]
    why: "Basil is a culinary herb and is already growing; the seeds are not plants yet."
objects:
  - id: trowel-1
    category: trowel
    position: [-0.40, 0.15, 0.02]
  - id: pruners-1
    category: pruning shears
    brand: "fiskars"
    position: [-0.30, 0.12, 0.01]
  - id: gloves-1
    category: gloves
    color: green
    position: [-0.20, 0.18, 0.01]
  - id: can-1
    category: watering can
    contents: water
    state: full
    position: [0.40, 0.45, 0.12]
  - id: bag-1
    category: bag
    brand: "miracle-gro"
    contents: potting soil
    position: [-0.35, 0.50, 0.12]
  - id: pot-1
    category: pot
    material: terracotta
    state: empty
    position: [0.00, 0.40, 0.06]
  - id: pot-2
    category: pot
    material: plastic
    contents: basil plant
    position: [0.15, 0.42, 0.08]
  - id: packet-1
    category: seed packet
    kind: tomato
    position: [0.05, 0.15, 0.00]
  - id: packet-2
    category: seed packet
    kind: sunflower
    position: [0.12, 0.15, 0.00]
  - id: twine-1
    category: twine
    position: [0.25, 0.20, 0.04]
  - id: glass-1
    category: glass
    contents: lemonade
    state: cold
    position: [0.40, 0.15, 0.06]
