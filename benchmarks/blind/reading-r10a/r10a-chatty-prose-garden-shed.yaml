name: r10a-chatty-prose-garden-shed
batch: "reading-r10a"
style: "chatty-prose"
description: >
  Right, so the potting bench in the shed. I was out there most of Saturday morning until it
  started to drizzle, and I left everything exactly where I dropped it, which my wife will
  tell you is very me. My old trowel's at the front on the left, rusty as anything, I keep
  meaning to replace it. Next to it there's one green glove; no idea where the other one
  went, probably the compost heap. Three seed packets are lying in the middle, tomatoes,
  basil and sweet peas, and the basil's the one that's already open. Behind them are a
  couple of little terracotta pots: the left one has a rather sad geranium in it that I'm
  trying to nurse back to life, the right one's empty. There's a ball of twine just to the
  right of the pots. The blue watering can is at the back right, about half full, and my
  thermos of tea, gone cold by now I expect, is right at the front edge on the right.
requests:
  - text: pass me the basil seeds
    targets: [packet-2]
  - text: a seed packet, any of them
    targets: [packet-1, packet-2, packet-3]
  - text: the empty pot
    targets: [pot-2]
  - text: can you get me the geranium
    targets: [geranium-1]
  - text: my flask of tea
    targets: [thermos-1]
  - text: the trowel
    targets: [trowel-1]
objects:
  - id: trowel-1
    category: trowel
    position: [-0.45, 0.15, 0.02]
    state: rusty
  - id: glove-1
    category: glove
    position: [-0.3, 0.15, 0.01]
    color: green
  - id: packet-1
    category: seed packet
    position: [-0.08, 0.35, 0.003]
    kind: tomato
  - id: packet-2
    category: seed packet
    position: [0.0, 0.35, 0.003]
    kind: basil
    state: open
  - id: packet-3
    category: seed packet
    position: [0.08, 0.35, 0.003]
    kind: sweet pea
  - id: pot-1
    category: pot
    position: [-0.1, 0.55, 0.05]
    material: terracotta
  - id: geranium-1
    category: geranium
    position: [-0.1, 0.55, 0.13]
    in: pot-1
    state: sad
  - id: pot-2
    category: pot
    position: [0.05, 0.55, 0.05]
    material: terracotta
    state: empty
  - id: twine-1
    category: twine
    position: [0.18, 0.55, 0.04]
  - id: can-1
    category: watering can
    position: [0.45, 0.65, 0.15]
    color: blue
    state: half full
  - id: thermos-1
    category: thermos
    position: [0.45, 0.08, 0.12]
    contents: tea
    state: cold
