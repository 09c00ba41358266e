name: r14b-terse-list-shed
batch: "reading-r14b"
style: "terse-list"
description: >-
  potting bench: trowel, hand fork, ball of green twine, 3 seed packets (carrot,
  pea, basil), gloves, red plastic watering can, two clay pots - one small, one big
requests:
  - text: the big pot
    targets: [pot-2]
  - text: basil seeds
    targets: [seed-packet-3]
  - text: give me a packet of seeds
    targets: [seed-packet-1, seed-packet-2, seed-packet-3]
  - text: the watering can
    targets: [watering-can-1]
  - text: hand me the trowel
    targets: [trowel-1]
  - text: a clay pot
    targets: [pot-1, pot-2]
objects:
  - id: trowel-1
    category: trowel
    position: [-0.45, 0.20, 0.02]
  - id: hand-fork-1
    category: hand fork
    position: [-0.35, 0.18, 0.02]
  - id: twine-1
    category: twine
    position: [-0.15, 0.45, 0.04]
    color: green
  - id: seed-packet-1
    category: seed packet
    position: [0.00, 0.20, 0.003]
    kind: carrot
  - id: seed-packet-2
    category: seed packet
    position: [0.08, 0.20, 0.003]
    kind: pea
  - id: seed-packet-3
    category: seed packet
    position: [0.16, 0.20, 0.003]
    kind: basil
  - id: gloves-1
    category: gloves
    position: [0.30, 0.15, 0.01]
  - id: watering-can-1
    category: watering can
    position: [0.45, 0.55, 0.12]
    color: red
    material: plastic
  - id: pot-1
    category: pot
    position: [0.10, 0.55, 0.05]
    material: clay
    size: 1
  - id: pot-2
    category: pot
    position: [0.25, 0.60, 0.09]
    material: clay
    size: 2
