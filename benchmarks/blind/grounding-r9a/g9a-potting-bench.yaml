name: g9a-potting-bench
batch: "grounding-r9a"
description: >
  A potting bench in the shed with a green watering can full of water, a bag
  of Miracle-Gro compost, a hand trowel, a pair of secateurs, three empty
  terracotta pots, a plastic pot with a basil seedling in it, a packet of
  tomato seeds, a ball of garden twine, and a spray bottle of plant mister.
requests:
  - text: some pots that haven't got anything planted in them
    kind: combined
    targets: [pot-1, pot-2, pot-3]
  - text: something to dig a little hole with
    kind: use
    targets: [trowel-1]
  - text: a plant
    kind: category
    targets: [seedling-1, pot-4]
  - text: it's looking droopy, give it a drink, hand me the can
    kind: reference
    targets: [can-1]
  - text: something to tie the tomatoes up to the canes
    kind: use
    targets: [twine-1]
  - text: sharp enough to snip a stem
    kind: property
    targets: [secateurs-1]
  - text: a pot that isn't terracotta
    kind: negation
    targets: [pot-4]
objects:
  - {id: can-1, category: watering can, contents: water, color: green, position: [-0.50, 0.35, 0.15]}
  - {id: compost-1, category: bag of compost, brand: miracle-gro, position: [-0.30, 0.45, 0.15]}
  - {id: trowel-1, category: trowel, position: [-0.15, 0.15, 0.02]}
  - {id: secateurs-1, category: secateurs, position: [-0.05, 0.20, 0.02]}
  - {id: pot-1, category: pot, material: terracotta, state: empty, position: [0.10, 0.35, 0.06]}
  - {id: pot-2, category: pot, material: terracotta, state: empty, position: [0.18, 0.35, 0.06]}
  - {id: pot-3, category: pot, material: terracotta, state: empty, position: [0.26, 0.35, 0.06]}
  - {id: pot-4, category: pot, material: plastic, contents: basil seedling, position: [0.35, 0.25, 0.05]}
  - {id: seedling-1, category: basil seedling, in: pot-4, position: [0.35, 0.25, 0.10]}
  - {id: seeds-1, category: seed packet, contents: tomato seeds, position: [0.45, 0.15, 0.01]}
  - {id: twine-1, category: twine, position: [0.50, 0.30, 0.04]}
  - {id: mister-1, category: spray bottle, contents: plant mister, position: [0.60, 0.35, 0.10]}
