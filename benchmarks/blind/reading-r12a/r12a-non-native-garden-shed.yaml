name: r12a-non-native-garden-shed
batch: "reading-r12a"
style: "non-native"
description: >
  In the shed, on work table: three flower pot, empty, they are made from clay,
  and the most big one is cracked. Gloves for garden, one pair, yellow colour.
  Also seed packets, two, one is tomato and other is basil. Small shovel with
  wooden handle. Watering can is green and have water inside until the half.
requests:
  - text: the cracked pot
    targets: [pot-3]
  - text: a flower pot
    targets: [pot-1, pot-2, pot-3]
  - text: the smallest pot
    targets: [pot-1]
  - text: the basil seeds
    targets: [packet-2]
  - text: hand me the gloves
    targets: [gloves-1]
  - text: the watering can
    targets: [can-1]
objects:
  - id: pot-1
    category: flower pot
    position: [-0.4, 0.5, 0.04]
    material: clay
    state: empty
    size: 1
  - id: pot-2
    category: flower pot
    position: [-0.28, 0.5, 0.05]
    material: clay
    state: empty
    size: 2
  - id: pot-3
    category: flower pot
    position: [-0.12, 0.5, 0.07]
    material: clay
    state: empty
    condition: cracked
    size: 3
  - id: gloves-1
    category: gloves
    position: [0.1, 0.2, 0.01]
    color: yellow
  - id: packet-1
    category: seed packet
    position: [0.25, 0.15, 0.003]
    kind: tomato
  - id: packet-2
    category: seed packet
    position: [0.32, 0.15, 0.003]
    kind: basil
  - id: trowel-1
    category: trowel
    position: [0.3, 0.35, 0.02]
    handle: wooden
  - id: can-1
    category: watering can
    position: [0.4, 0.6, 0.13]
    color: green
    contents: water
    state: half full
