name: r7b-typos-garden-shed
batch: "reading-r7b"
style: "typos"
description: >
  Garden shed tabel: secatuers, a ball of twien, thre terracota plant pots in a
  row (the midle one is craked), a packet of tomatoe seeds, a wattering can and
  some work gloves.
requests:
  - text: the cracked pot
    targets: [pot-2]
  - text: a plant pot
    targets: [pot-1, pot-2, pot-3]
  - text: the twine
    targets: [ball-1]
  - text: the tomato seeds
    targets: [packet-1]
  - text: secateurs
    targets: [secateurs-1]
  - text: the gloves
    targets: [gloves-1]
objects:
  - id: secateurs-1
    category: secateurs
    position: [-0.40, 0.20, 0.015]
  - id: ball-1
    category: ball
    position: [-0.25, 0.35, 0.04]
    contents: twine
  - id: pot-1
    category: plant pot
    position: [-0.05, 0.50, 0.07]
    material: terracotta
  - id: pot-2
    category: plant pot
    position: [0.12, 0.50, 0.07]
    material: terracotta
    state: cracked
  - id: pot-3
    category: plant pot
    position: [0.29, 0.50, 0.07]
    material: terracotta
  - id: packet-1
    category: packet
    position: [0.10, 0.20, 0.005]
    contents: tomato seeds
  - id: watering-can-1
    category: watering can
    position: [0.45, 0.30, 0.12]
  - id: gloves-1
    category: gloves
    position: [-0.15, 0.15, 0.01]
    kind: work
