name: r7b-child-garden-shed
batch: "reading-r7b"
style: "child"
description: >
  Me and grandpa did planting in the shed!!! There are three pots in a line.
  The first one has a sunflower seed in it and the next one has nothing and
  the last one has a tomato plant and its MINE. Grandpas gloves are there and
  they are really really big and dirty. Theres a green watering can and a
  little shovel. And a jar with a worm I found, his name is Wiggles.
requests:
  - text: the empty pot
    targets: [pot-2]
  - text: the pot with the tomato plant
    targets: [pot-3]
  - text: a pot
    targets: [pot-1, pot-2, pot-3]
  - text: grandpa's gloves
    targets: [gloves-1]
  - text: can I see Wiggles
    targets: [jar-1]
  - text: the watering can
    targets: [watering-can-1]
objects:
  - id: pot-1
    category: pot
    position: [-0.30, 0.40, 0.06]
    contents: sunflower seed
  - id: pot-2
    category: pot
    position: [-0.10, 0.40, 0.06]
    state: empty
  - id: pot-3
    category: pot
    position: [0.10, 0.40, 0.08]
    contents: tomato plant
  - id: gloves-1
    category: gloves
    position: [0.35, 0.20, 0.02]
    state: dirty
  - id: watering-can-1
    category: watering can
    position: [0.40, 0.60, 0.12]
    color: green
  - id: shovel-1
    category: shovel
    position: [-0.20, 0.15, 0.02]
  - id: jar-1
    category: jar
    position: [0.05, 0.15, 0.05]
    contents: worm
