name: r6a-stacks-piles-laundry
batch: "reading-r6a"
style: "stacks-piles"
description: >
  Folding table in the laundry room, two piles of clean stuff on it. Left pile, bottom up: jeans,
  a grey hoodie, then two white t-shirts. The right pile is towels - big bath towel on the bottom
  and two green hand towels on top of it. The laundry basket at the back is full of odd socks, and
  the iron's standing upright next to it.
requests:
  - text: "the jeans"
    targets: [jeans-1]
  - text: "a white t-shirt"
    targets: [tshirt-1, tshirt-2]
  - text: "the t-shirt on top"
    targets: [tshirt-2]
  - text: "a hand towel"
    targets: [towel-2, towel-3]
  - text: "a towel"
    targets: [towel-1, towel-2, towel-3]
  - text: "the iron"
    targets: [iron-1]
  - text: "the hoodie"
    targets: [hoodie-1]
objects:
  - id: jeans-1
    category: jeans
    position: [-0.3, 0.35, 0.02]
  - id: hoodie-1
    category: hoodie
    position: [-0.3, 0.35, 0.05]
    rests_on: jeans-1
    color: grey
  - id: tshirt-1
    category: t-shirt
    position: [-0.3, 0.35, 0.07]
    rests_on: hoodie-1
    color: white
  - id: tshirt-2
    category: t-shirt
    position: [-0.3, 0.35, 0.08]
    rests_on: tshirt-1
    color: white
  - id: towel-1
    category: towel
    position: [0.3, 0.35, 0.02]
    kind: bath
    size: big
  - id: towel-2
    category: towel
    position: [0.3, 0.35, 0.045]
    rests_on: towel-1
    kind: hand
    color: green
  - id: towel-3
    category: towel
    position: [0.3, 0.35, 0.06]
    rests_on: towel-2
    kind: hand
    color: green
  - id: basket-1
    category: laundry basket
    position: [-0.1, 0.7, 0.15]
    contents: odd socks
  - id: iron-1
    category: iron
    position: [0.2, 0.7, 0.08]
    state: upright
