name: r4a-chatty-prose-garden-shed
batch: "reading-r4a"
style: "chatty-prose"
description: >
  So I was out in the shed this morning trying to get the tomatoes started
  before the weather turns, and of course I got distracted halfway through and
  came in for a cup of tea, so everything's still out on the potting bench. My
  good trowel is on there, the one with the red handle my neighbour gave me
  when she moved away, and next to it is the old rusty one I really should
  throw out one of these days. There are a couple of seed packets, tomato and
  basil I think, lying by the pots. The pots! Three little terracotta ones in a
  row; I already filled the one on the left with soil, but the other two are
  still empty. My gardening gloves are in a heap at the back, green ones, a bit
  muddy. Oh, and there's a ball of twine, and my watering can, the blue plastic
  one, not the metal one, that one's still over in the greenhouse.
requests:
  - text: "the trowel with the red handle"
    targets: [trowel-1]
  - text: "hand me a trowel"
    targets: [trowel-1, trowel-2]
  - text: "one of the empty pots"
    targets: [pot-2, pot-3]
  - text: "the basil seeds"
    targets: [packet-2]
  - text: "my gloves"
    targets: [gloves-1]
  - text: "bring me the metal watering can"
    targets: []
  - text: "the pot on the left"
    targets: [pot-1]
objects:
  - id: trowel-1
    category: trowel
    position: [-0.1, 0.3, 0.02]
    handle: red
  - id: trowel-2
    category: trowel
    position: [0.0, 0.3, 0.02]
    state: rusty
    age: old
  - id: packet-1
    category: seed packet
    position: [-0.3, 0.2, 0.002]
    kind: tomato
  - id: packet-2
    category: seed packet
    position: [-0.2, 0.2, 0.002]
    kind: basil
  - id: pot-1
    category: pot
    position: [-0.3, 0.45, 0.05]
    material: terracotta
    contents: soil
  - id: pot-2
    category: pot
    position: [-0.15, 0.45, 0.05]
    material: terracotta
    state: empty
  - id: pot-3
    category: pot
    position: [0.0, 0.45, 0.05]
    material: terracotta
    state: empty
  - id: gloves-1
    category: gloves
    position: [0.1, 0.75, 0.02]
    color: green
    state: muddy
  - id: twine-1
    category: twine
    position: [0.3, 0.5, 0.04]
  - id: can-1
    category: watering can
    position: [0.45, 0.55, 0.12]
    color: blue
    material: plastic
