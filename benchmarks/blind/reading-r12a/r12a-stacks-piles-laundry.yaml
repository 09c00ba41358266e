name: r12a-stacks-piles-laundry
batch: "reading-r12a"
style: "stacks-piles"
description: >
  Folded laundry on the utility room table. Left pile of towels, bottom up:
  white, white, grey, then a little yellow hand towel on top. In the middle a
  pile of t-shirts: black at the bottom, a striped one on that, then a plain
  white one. On the right, two pairs of jeans folded on top of each other, the
  dark pair underneath the light blue pair. The iron is standing up at the
  back.
requests:
  - text: the hand towel
    targets: [towel-4]
  - text: a white towel
    targets: [towel-1, towel-2]
  - text: the striped t-shirt
    targets: [tshirt-2]
  - text: pass me the black t-shirt
    targets: [tshirt-1]
  - text: the dark jeans
    targets: [jeans-1]
  - text: give me a towel
    targets: [towel-1, towel-2, towel-3, towel-4]
objects:
  - id: towel-1
    category: towel
    position: [-0.4, 0.3, 0.02]
    color: white
  - id: towel-2
    category: towel
    position: [-0.4, 0.3, 0.06]
    rests_on: towel-1
    color: white
  - id: towel-3
    category: towel
    position: [-0.4, 0.3, 0.1]
    rests_on: towel-2
    color: grey
  - id: towel-4
    category: towel
    position: [-0.4, 0.3, 0.13]
    rests_on: towel-3
    color: yellow
    kind: hand towel
  - id: tshirt-1
    category: t-shirt
    position: [0.0, 0.3, 0.01]
    color: black
  - id: tshirt-2
    category: t-shirt
    position: [0.0, 0.3, 0.03]
    rests_on: tshirt-1
    pattern: striped
  - id: tshirt-3
    category: t-shirt
    position: [0.0, 0.3, 0.05]
    rests_on: tshirt-2
    color: white
    pattern: plain
  - id: jeans-1
    category: jeans
    position: [0.4, 0.3, 0.02]
    color: dark
  - id: jeans-2
    category: jeans
    position: [0.4, 0.3, 0.06]
    rests_on: jeans-1
    color: light blue
  - id: iron-1
    category: iron
    position: [0.0, 0.7, 0.1]
