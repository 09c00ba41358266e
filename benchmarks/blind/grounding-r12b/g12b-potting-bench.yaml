name: g12b-potting-bench
batch: "grounding-r12b"
description: >
  A potting bench in the garden shed. There's a bag of Miracle-Gro potting soil,
  an empty terracotta pot, a plastic pot with a basil seedling growing in it, a
  watering can full of water, a trowel, a pair of pruning shears, a pair of
  gardening gloves, a packet of tomato seeds, a packet of sunflower seeds, a
  spray bottle of neem oil, a ball of twine and an open bag of David roasted
  sunflower seeds someone has been snacking on.
requests:
  - text: hand me some seeds
    kind: category
    targets: [packet-1, packet-2, bag-2]
    why: the roasted snack seeds are seeds too
  - text: sunflower seeds I can actually put in the ground
    kind: combined
    targets: [packet-2]
    why: roasted seeds won't grow
  - text: I need to dig a little hole for this bulb
    kind: use
    targets: [trowel-1]
  - text: the roses are crawling with aphids
    kind: need
    targets: [bottle-1]
  - text: is there anything here I could eat?
    kind: property
    targets: [bag-2, plant-1]
    why: the roasted seeds are a snack; basil leaves are edible too
  - text: a pot that doesn't already have something growing in it
    kind: negation
    targets: [pot-1]
  - text: either the tomato seeds or the sunflower ones
    kind: alternative
    targets: [packet-1, packet-2, bag-2]
    why: the roasted bag is also sunflower seeds; a person might well mean it
objects:
  - {id: bag-1, category: bag, brand: miracle-gro, contents: potting soil, position: [-0.55, 0.45, 0.15]}
  - {id: pot-1, category: pot, material: terracotta, state: empty, position: [-0.35, 0.40, 0.07]}
  - {id: pot-2, category: pot, material: plastic, position: [-0.20, 0.40, 0.06]}
  - {id: plant-1, category: plant, type: basil, state: seedling, in: pot-2, position: [-0.20, 0.40, 0.12]}
  - {id: can-1, category: watering can, contents: water, position: [0.00, 0.45, 0.14]}
  - {id: trowel-1, category: trowel, position: [-0.40, 0.12, 0.01]}
  - {id: shears-1, category: pruning shears, position: [-0.25, 0.12, 0.01]}
  - {id: gloves-1, category: gardening gloves, position: [-0.08, 0.12, 0.01]}
  - {id: packet-1, category: seed packet, contents: tomato seeds, position: [0.10, 0.15, 0.00]}
  - {id: packet-2, category: seed packet, contents: sunflower seeds, position: [0.18, 0.15, 0.00]}
  - {id: bottle-1, category: spray bottle, contents: neem oil, position: [0.30, 0.40, 0.10]}
  - {id: twine-1, category: twine, position: [0.42, 0.20, 0.04]}
  - {id: bag-2, category: bag, brand: david, contents: roasted sunflower seeds, state: open, position: [0.52, 0.30, 0.06]}
