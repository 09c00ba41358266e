name: r9a-child-garden
batch: "reading-r9a"
style: "child"
description: >
  This is grandpas table in the shed. It has lots of stuff. Theres a watering can its yellow and
  its really heavy. There is flower pots, three, one on top of the other one on top of the other one
  like a tower and the top one is the smallest. Theres gloves that are muddy and yucky. And a
  snail shell!! But no snail in it. And a packet of seeds with sunflowers on.
requests:
  - text: the top flower pot
    targets: [pot-3]
  - text: a flower pot
    targets: [pot-1, pot-2, pot-3]
  - text: the watering can
    targets: [can-1]
  - text: the snail shell
    targets: [shell-1]
  - text: the sunflower seeds
    targets: [seeds-1]
objects:
  - id: can-1
    category: watering can
    position: [-0.40, 0.40, 0.12]
    color: yellow
    state: heavy
  - id: pot-1
    category: flower pot
    position: [0.10, 0.45, 0.06]
    size: 3
  - id: pot-2
    category: flower pot
    position: [0.10, 0.45, 0.16]
    rests_on: pot-1
    size: 2
  - id: pot-3
    category: flower pot
    position: [0.10, 0.45, 0.24]
    rests_on: pot-2
    size: 1
  - id: gloves-1
    category: gloves
    position: [0.35, 0.20, 0.02]
    state: muddy
  - id: shell-1
    category: snail shell
    position: [-0.10, 0.10, 0.01]
    state: empty
  - id: seeds-1
    category: packet of seeds
    position: [0.20, 0.10, 0.005]
    kind: sunflower
