name: r8b-digits-shed
batch: "reading-r8b"
style: "digits"
description: >
  Potting table in the shed has 4 terracotta pots, 2 of them with seedlings
  already. Also a pair of gardening gloves (green), 3 seed packets - tomato,
  basil, carrot - a couple of trowels, 1 spray bottle about 1/2 full and 1
  ball of twine.
requests:
  - text: a pot with seedlings in it
    targets: [pot-1, pot-2]
  - text: one of the terracotta pots
    targets: [pot-1, pot-2, pot-3, pot-4]
  - text: the basil seeds
    targets: [packet-2]
  - text: a trowel
    targets: [trowel-1, trowel-2]
  - text: my gloves
    targets: [gloves-1]
  - text: the twine
    targets: [twine-1]
objects:
  - id: pot-1
    category: pot
    material: terracotta
    contents: seedlings
    position: [-0.4, 0.55, 0.06]
  - id: pot-2
    category: pot
    material: terracotta
    contents: seedlings
    position: [-0.25, 0.55, 0.06]
  - id: pot-3
    category: pot
    material: terracotta
    position: [-0.1, 0.55, 0.06]
  - id: pot-4
    category: pot
    material: terracotta
    position: [0.05, 0.55, 0.06]
  - id: gloves-1
    category: gardening gloves
    color: green
    position: [0.35, 0.2, 0.01]
  - id: packet-1
    category: seed packet
    kind: tomato
    position: [-0.2, 0.2, 0.002]
  - id: packet-2
    category: seed packet
    kind: basil
    position: [-0.1, 0.2, 0.002]
  - id: packet-3
    category: seed packet
    kind: carrot
    position: [0.0, 0.2, 0.002]
  - id: trowel-1
    category: trowel
    position: [0.2, 0.4, 0.015]
  - id: trowel-2
    category: trowel
    position: [0.28, 0.42, 0.015]
  - id: bottle-1
    category: spray bottle
    state: half full
    position: [0.45, 0.6, 0.12]
  - id: twine-1
    category: twine
    position: [0.4, 0.45, 0.04]
