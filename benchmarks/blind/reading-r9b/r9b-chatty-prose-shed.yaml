name: r9b-chatty-prose-shed
batch: "reading-r9b"
style: "chatty-prose"
description: >
  So the potting bench in the shed, right, it's been ages since I tidied it, Dave keeps
  saying he'll do it and never does. You'll see the trowel, the one with the red handle,
  lying across a bag of compost. Then there are some terracotta pots, three of them I think,
  just stacked loosely wherever, well not stacked, just sitting in a row near the window. My
  gardening gloves are there too, the yellow ones, a bit muddy. And there's a watering can,
  green plastic, which leaks, so don't fill it. Oh! And a packet of tomato seeds I bought in
  March and completely forgot about, typical me.
requests:
  - text: hand me the trowel
    targets: [trowel-1]
  - text: grab one of the pots
    targets: [pot-1, pot-2, pot-3]
  - text: the seeds
    targets: [packet-1]
  - text: my gloves
    targets: [gloves-1]
  - text: the compost
    targets: [bag-1]
objects:
  - {id: bag-1, category: bag, contents: compost, position: [-0.2, 0.3, 0.08]}
  - {id: trowel-1, category: trowel, color: red, rests_on: bag-1, position: [-0.2, 0.3, 0.17]}
  - {id: pot-1, category: pot, material: terracotta, position: [0.1, 0.6, 0.06]}
  - {id: pot-2, category: pot, material: terracotta, position: [0.25, 0.6, 0.06]}
  - {id: pot-3, category: pot, material: terracotta, position: [0.4, 0.6, 0.06]}
  - {id: gloves-1, category: gloves, color: yellow, state: muddy, position: [0.2, 0.2, 0.01]}
  - {id: can-1, category: watering can, color: green, material: plastic, position: [-0.45, 0.5, 0.12]}
  - {id: packet-1, category: packet, contents: tomato seeds, position: [0.0, 0.1, 0.01]}
