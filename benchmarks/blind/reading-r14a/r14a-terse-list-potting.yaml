name: r14a-terse-list-potting
batch: "reading-r14a"
style: "terse-list"
description: >
  trowel; secateurs; ball of twine; seed packets x3 - tomato, basil, carrot;
  watering can; clay pot; another clay pot, smaller; gloves
requests:
  - text: the basil seeds
    targets: [packet-2]
  - text: give me a packet of seeds
    targets: [packet-1, packet-2, packet-3]
  - text: the smaller pot
    targets: [pot-2]
  - text: a flower pot
    targets: [pot-1, pot-2]
  - text: pass me the pruning shears
    targets: [secateurs-1]
  - text: string, I need some string
    targets: [twine-1]
objects:
  - id: trowel-1
    category: trowel
    position: [-0.45, 0.20, 0.02]
  - id: secateurs-1
    category: secateurs
    position: [-0.30, 0.15, 0.015]
  - id: twine-1
    category: twine
    position: [-0.15, 0.45, 0.04]
    kind: ball
  - id: packet-1
    category: seed packet
    position: [0.05, 0.20, 0.003]
    kind: tomato
  - id: packet-2
    category: seed packet
    position: [0.15, 0.20, 0.003]
    kind: basil
  - id: packet-3
    category: seed packet
    position: [0.25, 0.20, 0.003]
    kind: carrot
  - id: can-1
    category: watering can
    position: [0.45, 0.55, 0.15]
  - id: pot-1
    category: pot
    position: [0.10, 0.55, 0.08]
    material: clay
    size: 2
  - id: pot-2
    category: pot
    position: [0.28, 0.50, 0.06]
    material: clay
    size: 1
  - id: gloves-1
    category: gloves
    position: [-0.40, 0.55, 0.01]
