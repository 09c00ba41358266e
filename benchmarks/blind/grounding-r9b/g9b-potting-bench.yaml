name: g9b-potting-bench
batch: "grounding-r9b"
description: >
  A garden potting bench. There is a bag of Miracle-Gro potting soil, a green
  watering can full of water, a hand trowel, a pair of pruning shears, and a
  pair of gardening gloves. Two empty terracotta pots sit beside a clay pot with
  a basil plant in it. A packet of tomato seeds, a spray bottle, and a glass of
  lemonade are at the end.
requests:
  - text: the Miracle-Gro
    kind: brand
    targets: [bag-1]
  - text: this basil looks really droopy
    kind: need
    targets: [can-1, bottle-1]
    why: it needs water; the watering can and the spray bottle both work
  - text: one of the empty pots
    kind: combined
    targets: [pot-1, pot-2]
  - text: that leggy thing needs trimming, hand me something to cut it back
    kind: use
    targets: [shears-1]
  - text: the trowel or the gloves, I've got to dig
    kind: alternative
    targets: [trowel-1, gloves-1]
  - text: the one with the herb in it
    kind: reference
    targets: [pot-3]
  - text: any slug pellets around
    kind: category
    targets: []
    why: nothing for pests on the bench
objects:
  - {id: bag-1, category: bag, brand: miracle-gro, contents: potting soil, position: [-0.40, 0.40, 0.15]}
  - {id: can-1, category: watering can, color: green, contents: water, position: [-0.20, 0.35, 0.12]}
  - {id: trowel-1, category: trowel, position: [-0.05, 0.10, 0.01]}
  - {id: shears-1, category: pruning shears, position: [0.05, 0.10, 0.01]}
  - {id: gloves-1, category: gardening gloves, position: [0.15, 0.10, 0.01]}
  - {id: pot-1, category: pot, material: terracotta, state: empty, position: [0.00, 0.30, 0.06]}
  - {id: pot-2, category: pot, material: terracotta, state: empty, position: [0.10, 0.30, 0.06]}
  - {id: pot-3, category: pot, material: clay, position: [0.22, 0.30, 0.07]}
  - {id: basil-1, category: basil plant, in: pot-3, position: [0.22, 0.30, 0.15]}
  - {id: packet-1, category: seed packet, contents: tomato seeds, position: [0.35, 0.15, 0.00]}
  - {id: bottle-1, category: spray bottle, position: [0.40, 0.30, 0.10]}
  - {id: glass-1, category: glass, contents: lemonade, position: [0.48, 0.15, 0.07]}
