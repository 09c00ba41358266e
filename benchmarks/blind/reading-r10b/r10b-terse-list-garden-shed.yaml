name: r10b-terse-list-garden-shed
batch: "reading-r10b"
style: "terse-list"
description: >
  trowel, muddy gloves, three seed packets - carrot, basil, sunflower - ball of
  twine, secateurs, empty watering can, cactus in a clay pot
requests:
  - text: the basil seeds
    targets: [packet-2]
  - text: hand me a packet of seeds
    targets: [packet-1, packet-2, packet-3]
  - text: the cactus
    targets: [cactus-1]
  - text: something I can cut this stem with
    targets: [secateurs-1]
  - text: pass the gloves
    targets: [gloves-1]
objects:
  - id: trowel-1
    category: trowel
    position: [-0.4, 0.3, 0.02]
  - id: gloves-1
    category: gloves
    position: [-0.2, 0.2, 0.01]
    state: muddy
  - id: packet-1
    category: seed packet
    position: [0.0, 0.25, 0.003]
    kind: carrot
  - id: packet-2
    category: seed packet
    position: [0.1, 0.25, 0.003]
    kind: basil
  - id: packet-3
    category: seed packet
    position: [0.2, 0.25, 0.003]
    kind: sunflower
  - id: twine-1
    category: twine
    position: [0.35, 0.4, 0.04]
    kind: ball
  - id: secateurs-1
    category: secateurs
    position: [-0.1, 0.5, 0.015]
  - id: can-1
    category: watering can
    position: [0.4, 0.7, 0.15]
    state: empty
  - id: pot-1
    category: pot
    position: [-0.3, 0.65, 0.05]
    material: clay
  - id: cactus-1
    category: cactus
    position: [-0.3, 0.65, 0.12]
    in: pot-1
